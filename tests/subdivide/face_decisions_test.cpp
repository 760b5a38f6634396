// Face decisions (subdivide/face_decisions.h) on hand-built cut cells of a uniform tree (levels 3: leaf cells of 2
// lattice units). Region 1 holds the two diagonal corners p = (2, 2, 4) and q = (4, 4, 4) of the face z = 4 between
// cell A (z from 2 to 4) and cell B (z from 4 to 6); that face is the only ambiguous one.
#include <gtest/gtest.h>

#include <algorithm>

#include "block_scaffold.h"
#include "final_split_fixture.h"
#include "octree/surface_index.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/face_decisions.h"

namespace hexref {
namespace {

using testing::key_of;

bool is(LatticeIndex p, uint32_t i, uint32_t j, uint32_t k) { return p.i == i && p.j == j && p.k == k; }

struct TwoCells {
  std::vector<SurfaceObject> objects = {testing::box_object({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8})};
  SurfaceIndex surfaces{objects, {0}, testing::kUnitBox, 4};
  CellTree tree = testing::uniform_tree(3);
  CornerField field;
  // pq: |d| at p and q; others: at every other corner; b_roof: B's top corners are inside too.
  TwoCells(double pq, double others, bool b_roof) {
    field = testing::hand_field(tree, [&](LatticeIndex c) {
      const bool in = is(c, 2, 2, 4) || is(c, 4, 4, 4) || (b_roof && c.k == 6 && c.i >= 2 && c.i <= 4 && c.j >= 2 && c.j <= 4);
      return CornerData{in ? 1 : 0, VertexClass::Boundary, (is(c, 2, 2, 4) || is(c, 4, 4, 4)) ? pq : others};
    });
  }
  // The corner keys of the leaf at `origin` and the index of its face z = 4.
  std::array<uint64_t, 8> keys(LatticeIndex origin, int& face_z4) const {
    const Cell& cell = tree.cells()[tree.locate(origin)];
    std::array<uint64_t, 8> k;
    for (int c = 0; c < 8; ++c) k[c] = tree.corner_key(cell, c);
    for (int f = 0; f < 6; ++f)
      if (std::all_of(kHexFaces[f].begin(), kHexFaces[f].end(), [&](int c) { return tree.corner(cell, c).k == 4; })) face_z4 = f;
    return k;
  }
};

struct Decided {
  int8_t a = -2, b = -2;  // the face z = 4 as cells A and B read it
  int64_t flips = 0, kept = 0, snaps = 0;
  std::vector<uint64_t> kept_corners;
};

Decided decide(const TwoCells& s, double band) {
  CornerRegions regions(s.tree, s.field, band);
  FaceDecisions faces(s.tree, s.surfaces, s.field, regions);
  faces.decide();
  int fa = -1, fb = -1;
  const auto ka = s.keys({2, 2, 2}, fa), kb = s.keys({2, 2, 4}, fb);
  Decided d{faces.joined(ka)[fa], faces.joined(kb)[fb], faces.bridge_flips(), faces.bridges_kept(), regions.snaps(),
            faces.kept_bridge_corners()};
  // Every other face of A and B is not ambiguous.
  for (int f = 0; f < 6; ++f) {
    if (f != fa) EXPECT_EQ(faces.joined(ka)[f], -1);
    if (f != fb) EXPECT_EQ(faces.joined(kb)[f], -1);
  }
  return d;
}

TEST(FaceDecisions, TheFaceKeyIsTheSameFromBothCells) {
  const TwoCells s(1, 0.1, false);
  int fa = -1, fb = -1;
  const auto ka = s.keys({2, 2, 2}, fa), kb = s.keys({2, 2, 4}, fb);
  EXPECT_EQ(leaf_face_key(ka, fa), leaf_face_key(kb, fb));
  EXPECT_EQ(leaf_face_key(ka, fa), std::make_pair(key_of(2, 2, 4), key_of(4, 4, 4)));
  for (int f = 0; f < 6; ++f)
    if (f != fa) EXPECT_NE(leaf_face_key(ka, f), leaf_face_key(ka, fa));
}

// A block of a hex scaffold may number a cell's corners in any rotation: the face key does not depend on it.
TEST(FaceDecisions, TheFaceKeyIgnoresTheCornerNumbering) {
  const std::array<uint64_t, 8> key = {40, 17, 93, 5, 61, 28, 77, 12};
  auto corner_set = [](const std::array<uint64_t, 8>& k, int f) {
    std::array<uint64_t, 4> s;
    for (int i = 0; i < 4; ++i) s[i] = k[kHexFaces[f][i]];
    std::sort(s.begin(), s.end());
    return s;
  };
  for (const std::array<int, 8>& rotation : testing::cube_rotations()) {
    std::array<uint64_t, 8> turned;
    for (int c = 0; c < 8; ++c) turned[c] = key[rotation[c]];
    for (int g = 0; g < 6; ++g)
      for (int f = 0; f < 6; ++f)
        if (corner_set(turned, g) == corner_set(key, f)) EXPECT_EQ(leaf_face_key(turned, g), leaf_face_key(key, f));
  }
}

TEST(FaceDecisions, TheDecidersSeparationIsKeptWhereItMakesNoBridge) {
  const Decided d = decide(TwoCells(0.1, 1, false), 0);  // the outside pair dominates: separated
  EXPECT_EQ(d.a, 0);
  EXPECT_EQ(d.b, 0);
  EXPECT_EQ(d.flips, 0);
  EXPECT_EQ(d.kept, 0);
}

TEST(FaceDecisions, AJoinThatMakesABridgeIsFlippedForBothCells) {
  // The decider joins p and q; in A they meet only through the face (a bridge), and separating it makes no
  // bridge in B.
  const TwoCells s(1, 0.1, false);
  int fa = -1;
  const auto ka = s.keys({2, 2, 2}, fa);
  std::array<bool, 8> inside;
  std::array<double, 8> value;
  for (int c = 0; c < 8; ++c) {
    inside[c] = s.field.at(ka[c]).region == 1;
    value[c] = s.field.at(ka[c]).distance;
  }
  ASSERT_EQ(decide_faces(inside, value)[fa], 1);
  const Decided d = decide(s, 0);
  EXPECT_EQ(d.a, 0);
  EXPECT_EQ(d.b, 0);
  EXPECT_EQ(d.flips, 1);
  EXPECT_EQ(d.kept, 0);
}

TEST(FaceDecisions, ABridgeEitherWayIsKeptOrSnappedAway) {
  // With B's roof inside, separating the face makes B's outside corners meet only through it: a bridge both ways.
  const Decided kept = decide(TwoCells(1, 0.1, true), 0.05);  // no corner within the band
  EXPECT_EQ(kept.a, 1);
  EXPECT_EQ(kept.b, 1);
  EXPECT_EQ(kept.flips, 0);
  EXPECT_EQ(kept.kept, 1);
  EXPECT_EQ(kept.snaps, 0);
  std::vector<uint64_t> corners = kept.kept_corners;
  std::sort(corners.begin(), corners.end());
  std::vector<uint64_t> face = {key_of(2, 2, 4), key_of(4, 2, 4), key_of(4, 4, 4), key_of(2, 4, 4)};
  std::sort(face.begin(), face.end());
  EXPECT_EQ(corners, face);

  const Decided snapped = decide(TwoCells(1, 0.1, true), 0.2);  // the face's outside corners are within it
  EXPECT_EQ(snapped.snaps, 1);
  EXPECT_EQ(snapped.kept, 0);
  EXPECT_EQ(snapped.a, -1);  // one corner moved inside: the face is no longer ambiguous
  EXPECT_EQ(snapped.b, -1);
}

TEST(FaceDecisions, CornersOfTwoSurfacesInOneCellAreRefused) {
  const std::vector<SurfaceObject> objects = {testing::box_object({0.1, 0.1, 0.1}, {0.4, 0.4, 0.4}),
                                              testing::box_object({0.6, 0.6, 0.6}, {0.9, 0.9, 0.9})};
  const SurfaceIndex surfaces(objects, {0, 0}, testing::kUnitBox, 4);
  const CellTree tree = testing::uniform_tree(3);
  EXPECT_EQ(separating_sides(surfaces, {0, 1, 0, 0, 0, 0, 0, 0}, tree, tree.cells()[0]).inner, 1);
  const CutSides second = separating_sides(surfaces, {2, 2, 0, 0, 2, 0, 0, 0}, tree, tree.cells()[0]);
  EXPECT_EQ(second.object, 1);
  EXPECT_EQ(second.inner, 2);
  EXPECT_EQ(second.outer, 0);
  EXPECT_THROW(separating_sides(surfaces, {0, 1, 2, 0, 0, 0, 0, 0}, tree, tree.cells()[0]), SurfacesTooClose);
  EXPECT_THROW(separating_sides(surfaces, {1, 1, 2, 2, 1, 1, 2, 2}, tree, tree.cells()[0]), SurfacesTooClose);
}

}  // namespace
}  // namespace hexref
