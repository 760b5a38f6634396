// S31, the final split's vertex hash (subdivide/vertex_hash.h): one vertex per lattice point whatever the order of
// insertion and whichever block asks, and derived points keyed by their sources.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "block_scaffold.h"
#include "subdivide/vertex_hash.h"

namespace hexref {
namespace {

std::vector<LatticeIndex> grid_points(uint32_t n) {
  std::vector<LatticeIndex> p;
  for (uint32_t k = 0; k <= n; ++k)
    for (uint32_t j = 0; j <= n; ++j)
      for (uint32_t i = 0; i <= n; ++i) p.push_back({i, j, k});
  return p;
}

TEST(VertexHash, OneIdPerLatticePointWhateverTheInsertionOrder) {
  const Lattice lattice(Box3{{0, 0, 0}, {1, 1, 1}}, 3);
  const std::vector<LatticeIndex> points = grid_points(lattice.n());
  std::mt19937 rng(7);
  for (int order = 0; order < 4; ++order) {
    std::vector<LatticeIndex> shuffled = points;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    // Every point asked for twice, the second time after all the others.
    shuffled.insert(shuffled.end(), points.rbegin(), points.rend());
    std::vector<Vec3> vertices;
    VertexHash hash(lattice, vertices, 0);
    std::map<uint64_t, uint32_t> first_id;
    for (const LatticeIndex& p : shuffled) {
      const uint32_t id = hash.lattice_point(0, p);
      const auto [it, fresh] = first_id.try_emplace(Lattice::cuboid_key(p), id);
      EXPECT_EQ(it->second, id) << "a lattice point got two ids";
      EXPECT_EQ(vertices[id], lattice.cuboid_point(p));
    }
    EXPECT_EQ(vertices.size(), points.size());  // one vertex per point, none lost
    for (const LatticeIndex& p : points) {
      uint32_t id = UINT32_MAX;
      ASSERT_TRUE(hash.find_lattice_point(0, p, id));
      EXPECT_EQ(id, first_id.at(Lattice::cuboid_key(p)));
    }
  }
}

TEST(VertexHash, FindsOnlyWhatWasMade) {
  const Lattice lattice(Box3{{0, 0, 0}, {1, 1, 1}}, 3);
  std::vector<Vec3> vertices;
  VertexHash hash(lattice, vertices, 0);
  hash.lattice_point(0, {1, 2, 3});
  uint32_t id = 99;
  EXPECT_FALSE(hash.find_lattice_point(0, {3, 2, 1}, id));
  EXPECT_EQ(id, 99u);
  EXPECT_EQ(vertices.size(), 1u);  // finding never creates
}

// On a hex scaffold a point on a shared face, edge or vertex has one view per block: all of them get one vertex.
TEST(VertexHash, SharedScaffoldPointsGetOneVertexFromEveryBlock) {
  const testing::BlockGrid grid = testing::skewed_blocks(3);
  const Lattice lattice(grid.scaffold, Box3{{0, 0, 0}, {1, 1, 1}}, 2);
  std::vector<Vec3> vertices;
  VertexHash hash(lattice, vertices, 0);
  std::vector<BlockPoint> views;
  size_t shared = 0;
  for (uint32_t b = 0; b < lattice.blocks(); ++b)
    for (const LatticeIndex& p : grid_points(lattice.n())) {
      const uint32_t id = hash.lattice_point(b, p);
      lattice.representations(b, p, views);
      shared += views.size() > 1;
      for (const BlockPoint& v : views) EXPECT_EQ(hash.lattice_point(v.block, v.p), id);
    }
  EXPECT_GT(shared, 0u);
  // 2 x 2 x 2 blocks of 4^3 lattice cells each: the 9^3 points of the whole grid.
  EXPECT_EQ(vertices.size(), 9u * 9u * 9u);
}

TEST(VertexHash, DerivedPointsAreKeyedByTheirSources) {
  const Lattice lattice(Box3{{0, 0, 0}, {1, 1, 1}}, 3);
  std::vector<Vec3> vertices;
  VertexHash hash(lattice, vertices, 0);
  std::vector<uint32_t> ids;
  for (int i = 0; i < 12; ++i) ids.push_back(hash.add({double(i), double(i * i), 1.0}));

  const uint32_t m = hash.edge_midpoint(3, 7);
  EXPECT_EQ(hash.edge_midpoint(7, 3), m);
  EXPECT_NE(hash.edge_midpoint(3, 8), m);
  EXPECT_EQ(vertices[m], 0.5 * (vertices[3] + vertices[7]));

  // Polygons of every key size (quad key, inline key, general key): one vertex for any order of the same ids.
  for (size_t n : {3u, 4u, 5u, 10u, 12u}) {
    std::vector<uint32_t> polygon(ids.begin(), ids.begin() + n);
    const size_t before = vertices.size();
    const uint32_t c = hash.face_centroid(polygon);
    EXPECT_EQ(vertices.size(), before + 1);
    EXPECT_EQ(vertices[c], hash.average(polygon));
    std::rotate(polygon.begin(), polygon.begin() + 1, polygon.end());
    EXPECT_EQ(hash.face_centroid(polygon), c) << n << " ids, rotated";
    std::reverse(polygon.begin(), polygon.end());
    EXPECT_EQ(hash.face_centroid(polygon), c) << n << " ids, reversed";
    if (n == 12) continue;
    polygon.back() = ids[11];  // another polygon of the same size
    EXPECT_NE(hash.face_centroid(polygon), c) << n << " ids, another polygon";
  }

  int calls = 0;
  auto position = [&] { ++calls; return Vec3{0.25, 0, 0}; };
  const uint32_t e = hash.lattice_edge_point(Lattice::cuboid_key({0, 0, 0}), Lattice::cuboid_key({1, 0, 0}), position);
  EXPECT_EQ(hash.lattice_edge_point(Lattice::cuboid_key({0, 0, 0}), Lattice::cuboid_key({1, 0, 0}), position), e);
  EXPECT_EQ(calls, 1);  // the position is computed once, by the creator
  EXPECT_EQ(vertices[e], (Vec3{0.25, 0, 0}));
}

}  // namespace
}  // namespace hexref
