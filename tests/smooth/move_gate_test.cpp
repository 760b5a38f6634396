// The one move gate (quality/move_gate.h): a move that keeps every corner determinant positive but makes det J
// negative inside the hex is refused; the rules' bounds (min(before, floor), the second tier, the shape caps).
#include <gtest/gtest.h>

#include <cmath>

#include "exact/hex_validity.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"

namespace hexref {
namespace {

// Issue 18's counterexample (VTK order): every corner positive, det J < 0 on edge 7-6.
const HexPoints kInvertedInside = {Vec3{-0.03, 0.35, -0.49}, {1.46, -0.45, 0.30}, {1.10, 0.67, 0.36},
                                   {0.16, 1.82, 0.10},      {0.08, 0.00, 0.97},  {1.44, 0.01, 0.98},
                                   {0.68, 1.24, 0.75},      {0.81, 0.83, 1.21}};
// The same hex with vertex 6 elsewhere: certified valid. Moving vertex 6 from here to kInvertedInside[6] keeps
// all 8 corners positive at every point of the way (checked below), so a corner gate accepts the move.
const Vec3 kValidSix = kInvertedInside[6] + Vec3{0.4375, -0.25, 0.4375};

HexMesh one_hex(const HexPoints& x) {
  HexMesh m;
  m.vertices.assign(x.begin(), x.end());
  m.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  m.region.push_back(0);
  return m;
}

HexPoints unit_cube() {
  return {Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

TEST(MoveGate, RefusesAMoveThatKeepsEveryCornerPositiveButInvertsTheHexInside) {
  HexPoints start = kInvertedInside;
  start[6] = kValidSix;
  ASSERT_EQ(exact::certify_hex(start).validity, exact::HexValidity::Valid);
  HexMesh m = one_hex(start);
  MoveGate gate(m, GateRule{});
  gate.watch({0});
  EXPECT_TRUE(gate.passes());
  // Every position on the way keeps the corners positive; the gate follows the certificate, not the corners.
  for (int k = 1; k <= 16; ++k) {
    m.vertices[6] = kValidSix + (k / 16.0) * (kInvertedInside[6] - kValidSix);
    const HexPoints x = hex_points(m, 0);
    ASSERT_TRUE(corners_positive_exact(x)) << "step " << k;
    EXPECT_EQ(gate.passes(), exact::hex_certified_valid(x)) << "step " << k;
  }
  ASSERT_EQ(exact::certify_hex(hex_points(m, 0)).validity, exact::HexValidity::InvalidInterior);
  EXPECT_EQ(gate.verdict(), GateVerdict::Invalid);
  EXPECT_EQ(gate.failing(), std::vector<uint32_t>{0});
  EXPECT_EQ(judge_hex(kInvertedInside, HexLimits{}), GateVerdict::Invalid);
  EXPECT_FALSE(hex_valid(kInvertedInside));
  EXPECT_FALSE(hex_valid(m.vertices, m.hexes[0]));
  // The quality bound does not let it through either (its scaled Jacobian, 0.058, is above this bound).
  EXPECT_GT(scaled_jacobian(kInvertedInside), 0.05);
  EXPECT_EQ(judge_hex(kInvertedInside, GateRule{true, 0.05}.limits(1.0)), GateVerdict::Invalid);
}

TEST(MoveGate, AcceptsValidMovesAndRefusesInvertedCorners) {
  HexMesh m = one_hex(unit_cube());
  MoveGate gate(m, GateRule{});
  gate.watch({0});
  m.vertices[6] = {1.3, 1.2, 0.9};
  EXPECT_TRUE(gate.passes());
  m.vertices[6] = {0.2, 0.2, 0.2};  // through the hex: the corner at 6 inverts
  EXPECT_EQ(gate.verdict(), GateVerdict::Invalid);
  // With a quality bound it is still Invalid, not LowQuality (boundary merging counts the two apart).
  double written = 5;
  EXPECT_EQ(judge_hex(hex_points(m, 0), GateRule{true, 0.3}.limits(1.0), &written), GateVerdict::Invalid);
  EXPECT_LT(written, 0);
  EXPECT_EQ(judge_hex(hex_points(m, 0), HexLimits{-INFINITY, 2.0, 2.0}), GateVerdict::Invalid);
}

TEST(MoveGate, QualityBoundIsMinOfBeforeAndFloorAndRelaxLowersIt) {
  const GateRule rule{true, 0.3};
  EXPECT_EQ(rule.limits(0.9).min_scaled_jacobian, 0.3);
  EXPECT_EQ(rule.limits(0.1).min_scaled_jacobian, 0.1);
  EXPECT_EQ(GateRule{}.limits(0.9).min_scaled_jacobian, -INFINITY);  // validity only
  EXPECT_EQ(GateRule{}.limits(0.9).max_condition, INFINITY);

  // A cube (scaled Jacobian 1) sheared to about 0.5: below the floor 0.7 and its value before (1): refused;
  // after relax(0.4) (a caller's second tier) it passes; a validity-only gate never looks at the quality.
  HexMesh m = one_hex(unit_cube());
  MoveGate gate(m, GateRule{true, 0.7});
  gate.watch({0});
  EXPECT_EQ(gate.limits()[0].min_scaled_jacobian, 0.7);
  for (int k : {4, 5, 6, 7}) m.vertices[k] = m.vertices[k] + Vec3{1.5, 0, 0};  // 1 / sqrt(1 + 1.5^2) = 0.55
  const double q = scaled_jacobian(hex_points(m, 0));
  ASSERT_GT(q, 0.4);
  ASSERT_LT(q, 0.7);
  EXPECT_EQ(gate.verdict(), GateVerdict::LowQuality);
  gate.relax(0.4);
  EXPECT_EQ(gate.limits()[0].min_scaled_jacobian, 0.4);
  EXPECT_TRUE(gate.passes());
  MoveGate positivity(m, GateRule{});
  positivity.relax(0.9);  // no quality bound to relax
  positivity.watch({0});
  EXPECT_TRUE(positivity.passes());
  double written = -5;
  EXPECT_EQ(judge_hex(hex_points(m, 0), HexLimits{0.8}, &written), GateVerdict::LowQuality);
  EXPECT_EQ(written, q);  // the gate reports the scaled Jacobian it computed
}

TEST(MoveGate, ShapeCapsAreMaxOfBeforeAndCap) {
  HexMesh m = one_hex(unit_cube());
  // Edge ratio of the cube: 1. With a cap of 1.5, stretching to ratio 2 is refused, to 1.4 accepted.
  MoveGate gate(m, GateRule{false, 0, 0, 1.5});
  gate.watch({0});
  EXPECT_EQ(gate.limits()[0].max_edge_ratio, 1.5);
  EXPECT_EQ(gate.limits()[0].max_condition, INFINITY);
  for (int k : {1, 2, 5, 6}) m.vertices[k].x = 2;
  EXPECT_EQ(gate.verdict(), GateVerdict::BadShape);
  for (int k : {1, 2, 5, 6}) m.vertices[k].x = 1.4;
  EXPECT_TRUE(gate.passes());
  // A hex already beyond the cap may stay as bad as it was, not get worse.
  MoveGate again(m, GateRule{false, 0, 0, 1.2});
  again.watch({0});
  EXPECT_DOUBLE_EQ(again.limits()[0].max_edge_ratio, 1.4);
  for (int k : {1, 2, 5, 6}) m.vertices[k].x = 1.5;
  EXPECT_EQ(again.verdict(), GateVerdict::BadShape);
}

TEST(MoveGate, FailingListsEveryRefusedHexInWatchOrder) {
  // Two cubes side by side sharing face (1,2,6,5); vertex 6 (shared) pushed through the second one's far side.
  HexMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
                {2, 0, 0}, {2, 1, 0}, {2, 0, 1}, {2, 1, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {1, 8, 9, 2, 5, 10, 11, 6}};
  m.region = {0, 0};
  MoveGate gate(m, GateRule{});
  gate.watch({1, 0});
  EXPECT_TRUE(gate.passes());
  m.vertices[6] = {2.5, 1, 1};  // beyond x = 2: hex 1's corner at 6 inverts; hex 0 stays valid
  EXPECT_EQ(gate.failing(), std::vector<uint32_t>{1});
  m.vertices[6] = {-0.5, 1, 1};  // beyond x = 0: hex 0 inverts, hex 1 stays valid
  EXPECT_EQ(gate.failing(), std::vector<uint32_t>{0});
}

}  // namespace
}  // namespace hexref
