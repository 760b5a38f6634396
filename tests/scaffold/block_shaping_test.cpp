// Block shaping (scaffold/block_shaping.h): a 2x2x2 block grid whose inner point is pulled almost onto the plane of
// one block's three neighbours (that corner nearly flat, every corner still exactly positive) is shaped back above
// I-SCAF-SJ; every move keeps the blocks positive, points on the box stay in their box face, the volume stays the
// box's; good blocks are left as they are. On a built Voronoi scaffold that axis moves could not lift above the gate,
// the 26 directions do.
#include <gtest/gtest.h>

#include "../subdivide/block_scaffold.h"
#include "invariants/mesh_invariants.h"
#include "scaffold/block_quality.h"
#include "scaffold/block_shaping.h"
#include "scaffold_support.h"

namespace hexref::scaffold {
namespace {

HexMesh grid_with_centre_at(const Vec3& centre) {
  const HexScaffold s = hexref::testing::skewed_blocks(7, 0.0).scaffold;
  HexMesh m;
  m.vertices = s.points;
  m.hexes = s.hexes;
  m.region.assign(s.hexes.size(), 0);
  m.level.assign(s.hexes.size(), 0);
  for (Vec3& p : m.vertices)
    if (p.x == 0.5 && p.y == 0.5 && p.z == 0.5) p = centre;
  return m;
}

double worst_block(const HexMesh& m) {
  double worst = 1;
  for (size_t b = 0; b < m.hexes.size(); ++b) worst = std::min(worst, block_quality(m, b));
  return worst;
}

TEST(BlockShaping, ANearlyFlatCornerIsShapedAboveTheGate) {
  const Box3 box{{0, 0, 0}, {1, 1, 1}};
  // The block [0.5, 1]^3 has its neighbours (1, .5, .5), (.5, 1, .5), (.5, .5, 1) on the plane x + y + z = 2.
  HexMesh m = grid_with_centre_at({0.664, 0.664, 0.664});
  const HexMesh before = m;
  ASSERT_TRUE(check_jacobians(m).ok());
  ASSERT_LT(worst_block(m), kMinBlockQuality);
  const BlockShapingStats stats = shape_blocks(m, box, kBlockShapingTarget, kBlockShapingSweeps);
  EXPECT_LT(stats.min_quality_before, kMinBlockQuality);
  EXPECT_GT(stats.moves, 0);
  EXPECT_GE(stats.min_quality_after, kMinBlockQuality);
  EXPECT_DOUBLE_EQ(stats.min_quality_after, worst_block(m));
  EXPECT_TRUE(check_jacobians(m).ok());
  EXPECT_TRUE(check_block_quality(m).ok());
  EXPECT_TRUE(check_volume(m, box, 1e-12).ok());
  EXPECT_EQ(m.hexes, before.hexes);
  for (size_t v = 0; v < m.vertices.size(); ++v)
    for (int a = 0; a < 3; ++a)
      if (before.vertices[v][a] == 0 || before.vertices[v][a] == 1) EXPECT_EQ(m.vertices[v][a], before.vertices[v][a]);
}

TEST(BlockShaping, GoodBlocksStayWhereTheyAre) {
  HexMesh m = grid_with_centre_at({0.52, 0.49, 0.5});
  const HexMesh before = m;
  const BlockShapingStats stats = shape_blocks(m, Box3{{0, 0, 0}, {1, 1, 1}}, kBlockShapingTarget, kBlockShapingSweeps);
  EXPECT_EQ(stats.moves, 0);
  EXPECT_EQ(stats.blocks_below_target_before, 0);
  for (size_t v = 0; v < m.vertices.size(); ++v) EXPECT_EQ(m.vertices[v], before.vertices[v]);
}

// The coarse thick tori's scaffold (24 sites, 434 blocks, 63 below 0.05 as built): with moves along the axes only,
// 20 sweeps left 2 blocks below the gate (worst 0.043, measured), so meshing on it was refused; moves towards the 26
// lattice neighbours lift every block above it.
TEST(BlockShaping, DiagonalMovesLiftABuiltVoronoiScaffoldAboveTheGate) {
  const auto objects = testing::coarse_thick_tori();
  const Box3 domain = testing::domain_of(objects);
  const VoronoiScaffold s = build_voronoi_scaffold(objects, domain);
  ASSERT_TRUE(s.ok());
  const MeshingBlocks m = meshing_blocks(s.scaffold, domain);
  EXPECT_LT(m.shaping.min_quality_before, kMinBlockQuality);
  EXPECT_GE(m.shaping.min_quality_after, kMinBlockQuality);
  EXPECT_TRUE(m.ok()) << m.quality.violations << " blocks below the gate";
  EXPECT_TRUE(check_volume(m.blocks, domain, 1e-12).ok());
  EXPECT_EQ(m.blocks.hexes.size(), s.scaffold.hexes.size());
}

}  // namespace
}  // namespace hexref::scaffold
