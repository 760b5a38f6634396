// Corner snapping (subdivide/corner_snapping.h): a corner moves across the surface within its rule and not beyond:
// inside the band, once, between the two regions of its cells, with its 8 cells at the leaf level, and a simple
// point where the rule asks for one.
#include <gtest/gtest.h>

#include "final_split_fixture.h"
#include "subdivide/corner_snapping.h"

namespace hexref {
namespace {

using testing::hand_field;
using testing::key_of;

// Levels 4: leaf cells of 2 lattice units, leaf corners at even coordinates 0..16. Region 1 for i <= 8, its
// interface between the corner planes i = 8 and i = 10, whose corners are 0.05 from it; the rest 1 away.
CornerData half_space(LatticeIndex p) {
  CornerData d;
  d.region = p.i <= 8 ? 1 : 0;
  d.distance = (p.i == 8 || p.i == 10) ? 0.05 : 1.0;
  return d;
}

TEST(CornerSnapping, MovesABandCornerAcrossTheSurfaceOnce) {
  const CellTree tree = testing::uniform_tree(4);
  const CornerField field = hand_field(tree, half_space);
  CornerRegions regions(tree, field, 0.1);
  const BlockPoint p{0, {8, 6, 6}};
  EXPECT_EQ(regions.region(p), 1);
  EXPECT_TRUE(regions.snap(p, 1, 0, SnapRule::Simple));  // a flat interface: simple
  EXPECT_EQ(regions.region(p), 0);
  EXPECT_EQ(regions.region(key_of(8, 6, 6)), 0);
  EXPECT_EQ(regions.snaps(), 1);
  EXPECT_FALSE(regions.snap(p, 1, 0, SnapRule::Any));  // once per corner: never back
  EXPECT_EQ(regions.region(p), 0);
  EXPECT_EQ(field.at(key_of(8, 6, 6)).region, 1);  // the exact field is not touched
  regions.forget_snaps();
  EXPECT_EQ(regions.region(p), 1);
  EXPECT_EQ(regions.snaps(), 0);
}

TEST(CornerSnapping, NeverBeyondTheBand) {
  const CellTree tree = testing::uniform_tree(4);
  const CornerField field = hand_field(tree, half_space);
  CornerRegions regions(tree, field, 0.1);
  EXPECT_FALSE(regions.snap({0, {6, 6, 6}}, 1, 0, SnapRule::Any));  // 1 from the surface
  CornerRegions narrow(tree, field, 0.04);
  EXPECT_FALSE(narrow.snap({0, {8, 6, 6}}, 1, 0, SnapRule::Any));   // 0.05 > band 0.04
  EXPECT_EQ(narrow.snaps(), 0);
}

TEST(CornerSnapping, OnlyBetweenTheTwoRegionsOfItsCells) {
  const CellTree tree = testing::uniform_tree(4);
  // A third region at one corner of a cell around (8, 6, 6).
  const CornerField field = hand_field(tree, [](LatticeIndex p) {
    CornerData d = half_space(p);
    if (p.i == 10 && p.j == 8 && p.k == 8) d.region = 2;
    return d;
  });
  CornerRegions regions(tree, field, 0.1);
  EXPECT_FALSE(regions.snap({0, {8, 6, 6}}, 1, 0, SnapRule::Any));
  EXPECT_FALSE(regions.snap({0, {8, 2, 2}}, 2, 0, SnapRule::Any));  // in neither region asked for
  EXPECT_TRUE(regions.snap({0, {8, 2, 2}}, 1, 0, SnapRule::Any));   // far from the third region
}

TEST(CornerSnapping, TheSimpleRuleKeepsAMembraneWhole) {
  const CellTree tree = testing::uniform_tree(4);
  // Region 1 is the membrane i = 8, one corner plane thick: taking a corner out of it punches a hole.
  const CornerField field = hand_field(tree, [](LatticeIndex p) {
    CornerData d;
    d.region = p.i == 8 ? 1 : 0;
    d.distance = 0.05;
    return d;
  });
  CornerRegions regions(tree, field, 0.1);
  const BlockPoint p{0, {8, 6, 6}};
  EXPECT_FALSE(regions.snap(p, 1, 0, SnapRule::Simple));
  EXPECT_EQ(regions.region(p), 1);
  // A corner next to the membrane joins it through a face: JoinsOnce allows it; one between two membranes
  // would join two parts and is refused.
  EXPECT_TRUE(regions.snap({0, {10, 6, 6}}, 1, 0, SnapRule::JoinsOnce));
  EXPECT_TRUE(regions.snap(p, 1, 0, SnapRule::Any));  // Any may change the topology
}

TEST(CornerSnapping, JoinsOnceRefusesToJoinTwoParts) {
  const CellTree tree = testing::uniform_tree(4);
  const CornerField field = hand_field(tree, [](LatticeIndex p) {
    CornerData d;
    d.region = (p.i == 6 || p.i == 10) ? 1 : 0;  // two membranes with the corner plane i = 8 between them
    d.distance = 0.05;
    return d;
  });
  CornerRegions regions(tree, field, 0.1);
  EXPECT_FALSE(regions.snap({0, {8, 6, 6}}, 1, 0, SnapRule::JoinsOnce));
  EXPECT_FALSE(regions.snap({0, {8, 6, 6}}, 1, 0, SnapRule::Simple));  // a membrane of region 0: not simple
  EXPECT_TRUE(regions.snap({0, {8, 6, 6}}, 1, 0, SnapRule::Any));
}

TEST(CornerSnapping, OnlyWhereEveryCellAroundIsAtTheLeafLevel) {
  // Adaptive: only the cells touching (0.3, 0.3, 0.3) reach the leaf level.
  const Lattice lattice(testing::kUnitBox, 5);
  const Vec3 c{0.3, 0.3, 0.3};
  const CellTree tree(lattice, SplitMode::Adaptive, [&](uint32_t, LatticeIndex lo, LatticeIndex hi) {
    const Vec3 a = lattice.cuboid_point(lo), b = lattice.cuboid_point(hi);
    return a.x <= c.x && c.x <= b.x && a.y <= c.y && c.y <= b.y && a.z <= c.z && c.z <= b.z;
  });
  const CornerField field = hand_field(tree, [](LatticeIndex) { return CornerData{0, VertexClass::Boundary, 0.0}; });
  CornerRegions regions(tree, field, 1.0);
  int allowed = 0, refused = 0;
  for (const BlockPoint& p : field.points) {
    bool all_leaf_level = true;
    for (int o = 0; o < 8; ++o) {
      const int64_t q[3] = {int64_t(p.p.i) - !(o & 1), int64_t(p.p.j) - !(o & 2), int64_t(p.p.k) - !(o & 4)};
      if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= lattice.n() || q[1] >= lattice.n() || q[2] >= lattice.n()) continue;
      all_leaf_level &= tree.cells()[tree.locate({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})].level == tree.leaf_level();
    }
    const bool snapped = regions.snap(p, 1, 0, SnapRule::Any);
    EXPECT_EQ(snapped, all_leaf_level) << p.p.i << " " << p.p.j << " " << p.p.k;
    (snapped ? allowed : refused) += 1;
  }
  EXPECT_GT(allowed, 0);
  EXPECT_GT(refused, 0);
}

TEST(CornerSnapping, TheNeighbourhoodIsOneLeafCellAwayAndEmptyOutsideTheDomain) {
  const CellTree tree = testing::uniform_tree(4);
  const CornerField field = hand_field(tree, half_space);
  const CornerRegions regions(tree, field, 0.1);
  const Neighbourhood in = regions.neighbourhood({0, {8, 6, 6}}, 1, tree.leaf_level());
  for (int id = 0; id < 27; ++id) EXPECT_EQ(in[id], id % 3 <= 1) << id;  // dx = -1, 0: i = 6, 8
  const Neighbourhood at_corner = regions.neighbourhood({0, {0, 0, 0}}, 1, tree.leaf_level());
  for (int id = 0; id < 27; ++id) {
    const bool inside_domain = id % 3 >= 1 && (id / 3) % 3 >= 1 && id / 9 >= 1;
    EXPECT_EQ(at_corner[id], inside_domain) << id;
  }
}

}  // namespace
}  // namespace hexref
