// Thin-part repair (subdivide/thin_part_repair.h) on a hand-built wall: the corner planes k = 8 and 10 of a uniform
// tree (levels 4) are in the object for i <= 4 (the sampled part), and the thin edges (i, j, 8)-(i, j, 10) for
// i >= 6 cross the part no corner samples. The repair grows the sampled part along the plane k = 8 (the nearer
// corners) into the whole wall; the edges are listed farthest first, so it takes one pass per column of corners.
#include <gtest/gtest.h>

#include "final_split_fixture.h"
#include "octree/surface_index.h"
#include "subdivide/thin_part_repair.h"

namespace hexref {
namespace {

struct Wall {
  std::vector<SurfaceObject> objects = {testing::box_object({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8})};  // only its parent is read
  SurfaceIndex surfaces{objects, {0}, testing::kUnitBox, 4};
  CellTree tree = testing::uniform_tree(4);
  CornerField field = testing::hand_field(tree, [](LatticeIndex p) {
    CornerData d;
    d.region = ((p.k == 8 || p.k == 10) && p.i <= 4) ? 1 : 0;
    d.distance = p.k == 8 ? 0.01 : p.k == 10 ? 0.02 : 1.0;
    return d;
  });
  std::vector<ThinEdge> edges;
  Wall() {
    for (uint32_t i = 16; i >= 6; i -= 2)
      for (uint32_t j = 0; j <= 16; j += 2) edges.push_back({{0, {i, j, 8}}, {0, {i, j, 10}}, 0, true, 0.01, {}});
  }
};

TEST(ThinPartRepair, GrowsTheSampledPartIntoTheWallFromTheNearerCorners) {
  const Wall w;
  CornerRegions regions(w.tree, w.field, 0.1);
  ThinPartRepair repair(&w.edges, w.surfaces, w.field, regions);
  EXPECT_EQ(repair.snap(), static_cast<int64_t>(w.edges.size()));  // one corner per edge
  for (const ThinEdge& e : w.edges) {
    EXPECT_EQ(regions.region(e.a), 1);  // the nearer corner, in the plane of the sampled part
    EXPECT_EQ(regions.region(e.b), 0);
  }
  EXPECT_EQ(repair.snap(), 0);  // nothing left to do
}

TEST(ThinPartRepair, NothingBeyondTheBandOrWithoutEdges) {
  const Wall w;
  CornerRegions narrow(w.tree, w.field, 0.005);
  EXPECT_EQ(ThinPartRepair(&w.edges, w.surfaces, w.field, narrow).snap(), 0);
  CornerRegions regions(w.tree, w.field, 0.1);
  ThinPartRepair none(nullptr, w.surfaces, w.field, regions);
  EXPECT_EQ(none.snap(), 0);
  EXPECT_FALSE(none.retry(0, {Lattice::cuboid_key({6, 8, 8})}));
}

TEST(ThinPartRepair, ASnapOnAKeptBridgeIsWithdrawnAndTheRestRedone) {
  const Wall w;
  CornerRegions regions(w.tree, w.field, 0.1);
  ThinPartRepair repair(&w.edges, w.surfaces, w.field, regions);
  repair.snap();
  const uint64_t on_bridge = Lattice::cuboid_key({16, 8, 8}), never_snapped = Lattice::cuboid_key({16, 8, 10});
  EXPECT_FALSE(repair.retry(0, {never_snapped}));  // not one of its snaps: nothing to withdraw
  EXPECT_TRUE(repair.retry(0, {on_bridge, never_snapped}));
  EXPECT_EQ(regions.snaps(), 0);  // every snap forgotten, the bridge snaps too
  EXPECT_EQ(regions.region(on_bridge), 0);
  EXPECT_EQ(repair.snap(), static_cast<int64_t>(w.edges.size()) - 1);
  EXPECT_EQ(regions.region(on_bridge), 0);  // forbidden from now on
  EXPECT_FALSE(repair.retry(1, {on_bridge}));  // already forbidden
  EXPECT_FALSE(repair.retry(ThinPartRepair::kAttempts - 1, {Lattice::cuboid_key({16, 6, 8})}));  // attempts used up
}

}  // namespace
}  // namespace hexref
