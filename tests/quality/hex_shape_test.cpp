// hex_shape computes the scaled Jacobian, condition and edge ratio on shared edges and frames: it must give bitwise
// the values of the three separate calls, on good, distorted, inverted and collapsed hexes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "quality/jacobian.h"

namespace hexref {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const HexPoints& x) {
  const HexShape s = hex_shape(x);
  EXPECT_TRUE(same_bits(s.scaled_jacobian, scaled_jacobian(x))) << s.scaled_jacobian << " " << scaled_jacobian(x);
  EXPECT_TRUE(same_bits(s.condition, condition_number(x))) << s.condition << " " << condition_number(x);
  EXPECT_TRUE(same_bits(s.edge_ratio, edge_ratio(x))) << s.edge_ratio << " " << edge_ratio(x);
}

HexPoints unit_cube() {
  return {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0},
          Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{1, 1, 1}, Vec3{0, 1, 1}};
}

TEST(HexShape, BitwiseTheSeparateMeasuresOnPerturbedCubes) {
  std::mt19937 rng(11);
  for (double amplitude : {0.01, 0.2, 0.6, 1.5}) {  // from nearly cubes to badly inverted hexes
    std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
    for (int round = 0; round < 2000; ++round) {
      HexPoints x = unit_cube();
      for (Vec3& p : x) p += Vec3{jitter(rng), jitter(rng), jitter(rng)};
      expect_same(x);
    }
  }
}

TEST(HexShape, BitwiseTheSeparateMeasuresOnDegenerateHexes) {
  HexPoints collapsed_edge = unit_cube();
  collapsed_edge[1] = collapsed_edge[0];  // scaled Jacobian -1, edge ratio infinite
  expect_same(collapsed_edge);
  HexPoints mirrored = unit_cube();
  std::swap(mirrored[1], mirrored[3]);  // every determinant negative: condition infinite
  expect_same(mirrored);
  HexPoints flat = unit_cube();
  for (int i = 4; i < 8; ++i) flat[i].z = 0;  // zero volume
  expect_same(flat);
  EXPECT_EQ(hex_shape(unit_cube()).scaled_jacobian, 1.0);
  EXPECT_EQ(hex_shape(unit_cube()).condition, 1.0);
  EXPECT_EQ(hex_shape(unit_cube()).edge_ratio, 1.0);
}

}  // namespace
}  // namespace hexref
