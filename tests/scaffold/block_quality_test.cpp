// I-SCAF-SJ (scaffold/block_quality.h): well-shaped blocks pass; a block with a nearly flat corner, though every corner
// stays exactly positive, fails and is named; the bundled two ellipsoids' Voronoi scaffold passes.
#include <gtest/gtest.h>

#include "../subdivide/block_scaffold.h"
#include "examples/generators.h"
#include "input/load_input.h"
#include "invariants/mesh_invariants.h"
#include "scaffold/block_quality.h"
#include "scaffold/build_scaffold.h"

namespace hexref::scaffold {
namespace {

HexMesh mesh_of(const HexScaffold& s) {
  HexMesh m;
  m.vertices = s.points;
  m.hexes = s.hexes;
  m.region.assign(s.hexes.size(), 0);
  m.level.assign(s.hexes.size(), 0);
  return m;
}

TEST(BlockQuality, SkewedBlocksPassAndANearlyFlatBlockFails) {
  HexScaffold s = testing::skewed_blocks(4, 0.1).scaffold;
  EXPECT_TRUE(check_block_quality(mesh_of(s)).ok());
  // A unit cube whose corner (1,1,1) is pulled to (0.67, 0.67, 0.67), just past the plane of its three neighbours
  // (x + y + z = 2): every corner determinant stays positive (exact), that corner's scaled Jacobian is about 0.02.
  HexScaffold cube;
  cube.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0.67, 0.67, 0.67}, {0, 1, 1}};
  cube.hexes = {Hex{0, 1, 2, 3, 4, 5, 6, 7}};
  const HexMesh flat = mesh_of(cube);
  EXPECT_TRUE(check_jacobians(flat).ok());
  const InvariantReport r = check_block_quality(flat);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.violations, 1);
  ASSERT_FALSE(r.examples.empty());
  EXPECT_NE(r.examples.front().detail.find("block 0"), std::string::npos);
  EXPECT_LT(block_quality(flat, 0), kMinBlockQuality);
  EXPECT_GT(block_quality(flat, 0), 0);
}

TEST(BlockQuality, TwoEllipsoidsVoronoiScaffoldPasses) {
  const LoadedInput in = prepare_objects({{"two", examples::example("two-ellipsoids")}});
  const VoronoiScaffold v = build_voronoi_scaffold(in.objects, Box3{{-1.4, -1.3, -1.3}, {1.3, 1.4, 1.4}});
  ASSERT_TRUE(v.ok());
  const InvariantReport r = check_block_quality(to_hex_mesh(v.scaffold));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.checked, static_cast<int64_t>(v.scaffold.hexes.size()));
}

}  // namespace
}  // namespace hexref::scaffold
