// S59 boundary merging (decimate/boundary_merge.h) on a grid of unit cubes whose central block is object 1: the
// block's surface is the input, so the interface is exactly on it and every boundary face is coplanar with its
// neighbours. Merged pairs become 2x1x1 hexes with 4 hanging nodes each, the mesh passes I-CONF (2:1 coverage),
// I-HANG, I-IFACE, I-JAC and I-VOL, and the checks fail when a declared hanging node is removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "decimate/boundary_merge.h"
#include "invariants/mesh_invariants.h"
#include "octree/surface_index.h"
#include "quality/hex_volume.h"
#include "quality/jacobian.h"
#include "support/box_object.h"

namespace hexref {
namespace {

constexpr int kN = 8;             // cubes per axis; the domain is [0, 8]^3
constexpr int kLo = 2, kHi = 6;   // object 1: the block [2, 6]^3

uint32_t grid_id(int i, int j, int k) { return static_cast<uint32_t>((k * (kN + 1) + j) * (kN + 1) + i); }

HexMesh grid_mesh() {
  HexMesh m;
  for (int k = 0; k <= kN; ++k)
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i) m.vertices.push_back({double(i), double(j), double(k)});
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        m.hexes.push_back({grid_id(i, j, k), grid_id(i + 1, j, k), grid_id(i + 1, j + 1, k), grid_id(i, j + 1, k),
                           grid_id(i, j, k + 1), grid_id(i + 1, j, k + 1), grid_id(i + 1, j + 1, k + 1),
                           grid_id(i, j + 1, k + 1)});
        const bool inside = i >= kLo && i < kHi && j >= kLo && j < kHi && k >= kLo && k < kHi;
        m.region.push_back(inside ? 1 : 0);
        m.level.push_back(3);
      }
  return m;
}

// The block [2, 6]^3 as 12 outward triangles.
SurfaceObject block_surface() {
  SurfaceObject o = testing::box_object({kLo, kLo, kLo}, {kHi, kHi, kHi});
  o.file = "block";
  return o;
}

const Box3 kDomain{{0, 0, 0}, {kN, kN, kN}};

struct Merged {
  HexMesh before, after;
  BoundaryMergeStats stats;
};

Merged merge(double angle, const std::vector<FeatureTag>& tags = {}) {
  const std::vector<SurfaceObject> objects = {block_surface()};
  const SurfaceIndex surfaces(objects, {0}, kDomain, 6);
  Merged r;
  r.before = grid_mesh();
  r.after = r.before;
  BoundaryMergeOptions options;
  options.max_angle_degrees = angle;
  merge_boundary_cells(r.after, kDomain, surfaces, 0.5, tags, options, r.stats);
  return r;
}

void expect_valid(const HexMesh& m) {
  EXPECT_TRUE(check_hex_vertices(m).ok());
  EXPECT_TRUE(check_jacobians(m).ok());
  EXPECT_TRUE(check_unreferenced_vertices(m).ok());
  const InvariantReport conf = check_conformity(m, kDomain);
  EXPECT_TRUE(conf.ok()) << (conf.examples.empty() ? std::string() : conf.examples.front().detail);
  EXPECT_TRUE(check_volume(m, kDomain, 1e-12).ok());
  EXPECT_TRUE(check_hanging_nodes(m, 1e-12).ok());
  std::vector<InterfaceTopology> topology;
  const InvariantReport iface = check_interfaces(m, {0}, {2}, topology);
  EXPECT_TRUE(iface.ok()) << (iface.examples.empty() ? std::string() : iface.examples.front().detail);
}

TEST(BoundaryMerge, CoplanarBoundaryPairsBecomeOneHexWithFourHangingNodes) {
  const Merged r = merge(0);
  EXPECT_TRUE(r.stats.enabled);
  EXPECT_GT(r.stats.merged, 0);
  EXPECT_EQ(r.after.hexes.size(), r.before.hexes.size() - static_cast<size_t>(r.stats.merged));
  EXPECT_EQ(r.after.hanging.size(), static_cast<size_t>(4 * r.stats.merged));
  EXPECT_EQ(r.stats.hanging_added, 4 * r.stats.merged);
  EXPECT_EQ(r.stats.refused_inverted + r.stats.refused_quality + r.stats.refused_distance, 0);
  EXPECT_DOUBLE_EQ(r.stats.volume_moved, 0);  // unit cubes merge into exact 2x1x1 boxes
  // The region volumes are unchanged: 64 unit cubes of object 1.
  double object_volume = 0;
  int64_t two_by_one = 0;
  for (size_t e = 0; e < r.after.hexes.size(); ++e) {
    const HexPoints x = hex_points(r.after, e);
    Vec3 lo = x[0], hi = x[0];
    for (const Vec3& p : x)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    const Vec3 s = hi - lo;
    if (r.after.region[e] == 1) object_volume += s.x * s.y * s.z;
    two_by_one += s.x * s.y * s.z == 2;
  }
  EXPECT_DOUBLE_EQ(object_volume, 64);
  EXPECT_EQ(two_by_one, r.stats.merged);
  EXPECT_DOUBLE_EQ(r.stats.min_scaled_jacobian_after, 1);
  expect_valid(r.after);
}

// One level of constraints: no merged hex has a hanging corner, no node hangs twice, no master hangs.
TEST(BoundaryMerge, ConstraintsStayOneLevelDeep) {
  const Merged r = merge(0);
  ASSERT_GT(r.stats.merged, 0);
  std::vector<char> hanging(r.after.vertices.size(), 0);
  for (const HangingNode& h : r.after.hanging) {
    EXPECT_FALSE(hanging[h.vertex]) << "node " << h.vertex << " hangs twice";
    hanging[h.vertex] = 1;
  }
  for (const HangingNode& h : r.after.hanging)
    for (int k = 0; k < h.kind; ++k) EXPECT_FALSE(hanging[h.masters[k]]) << "master " << h.masters[k] << " hangs";
  int64_t merged_hexes = 0, adjacent_merged = 0;
  std::vector<int> merged_uses(r.after.vertices.size(), 0);
  for (size_t e = 0; e < r.after.hexes.size(); ++e) {
    if (std::abs(hex_volume(r.after.vertices, r.after.hexes[e]) - 2) > 1e-9) continue;
    ++merged_hexes;
    for (uint32_t v : r.after.hexes[e]) {
      EXPECT_FALSE(hanging[v]) << "merged hex " << e << " has the hanging corner " << v;
      adjacent_merged += merged_uses[v]++ == 1;
    }
  }
  EXPECT_EQ(merged_hexes, r.stats.merged);
  EXPECT_GT(adjacent_merged, 0);  // merged hexes may touch (end faces, edges, corners)
}

TEST(BoundaryMerge, ConformityAndInterfaceFailWithoutTheDeclaredHangingNodes) {
  Merged r = merge(0);
  ASSERT_GT(r.stats.merged, 0);
  // The first merge's node on the interface edge: drop its constraint.
  HexMesh m = r.after;
  m.hanging.erase(m.hanging.begin());
  EXPECT_FALSE(check_conformity(m, kDomain).ok());
  m.hanging.clear();
  std::vector<InterfaceTopology> topology;
  EXPECT_FALSE(check_interfaces(m, {0}, {2}, topology).ok());  // the interface has holes under merged faces
}

TEST(BoundaryMerge, FeatureVerticesAreNotMoved) {
  const HexMesh grid = grid_mesh();
  const Merged r = merge(0, std::vector<FeatureTag>(grid.vertices.size(), FeatureTag::Edge));
  EXPECT_EQ(r.stats.merged, 0);
  EXPECT_GT(r.stats.refused_feature, 0);
  EXPECT_EQ(r.after.hexes, r.before.hexes);
}

TEST(BoundaryMerge, OffLeavesTheMeshAlone) {
  const Merged r = merge(-1);
  EXPECT_FALSE(r.stats.enabled);
  EXPECT_EQ(r.after.hexes, r.before.hexes);
  EXPECT_TRUE(r.after.hanging.empty());
}

TEST(BoundaryMerge, AnInterfaceNodeThatWouldLeaveTheToleranceRefusesTheMerge) {
  // Bend the block's +x face outwards at one interface node: its pair's midpoint lies off the surface, beyond a
  // tolerance smaller than the bump.
  const std::vector<SurfaceObject> objects = {block_surface()};
  const SurfaceIndex surfaces(objects, {0}, kDomain, 6);
  HexMesh m = grid_mesh();
  for (Vec3& p : m.vertices)
    if (p.x == kHi && p.y > kLo && p.y < kHi && p.z > kLo && p.z < kHi) p.x += 0.2 * (int(p.y + p.z) % 2);
  BoundaryMergeOptions options;
  options.max_angle_degrees = 45;
  options.min_quality = 0;
  BoundaryMergeStats stats;
  merge_boundary_cells(m, kDomain, surfaces, 0.05, {}, options, stats);
  EXPECT_GT(stats.refused_distance, 0);
  expect_valid(m);
}

}  // namespace
}  // namespace hexref
