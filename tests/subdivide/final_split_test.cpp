// The final split as a whole (subdivide/final_split.h) and the two stages before it that it reads
// (vertex_classification.h, thin_parts.h), on a box object in the unit box: small enough to check every element.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "final_split_fixture.h"
#include "invariants/mesh_invariants.h"
#include "octree/surface_index.h"
#include "subdivide/final_split.h"
#include "subdivide/thin_parts.h"
#include "subdivide/vertex_classification.h"

namespace hexref {
namespace {

const Vec3 kLo{0.31, 0.31, 0.31}, kHi{0.69, 0.69, 0.69};  // never on a lattice plane of 1/16

CellTree adaptive_tree(const SurfaceIndex& surfaces, int levels) {
  const Lattice lattice(testing::kUnitBox, levels);
  return CellTree(lattice, SplitMode::Adaptive, [&](uint32_t block, LatticeIndex lo, LatticeIndex hi) {
    return surfaces.any_meets_box(lattice.cell_bounds(block, lo, hi));
  });
}

// Distance from p to the surface of the box lo..hi (inside or out).
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double outside = 0, inside = 1e9;
  for (int a = 0; a < 3; ++a) {
    const double below = lo[a] - p[a], above = p[a] - hi[a], gap = std::max({below, above, 0.0});
    outside += gap * gap;
    inside = std::min({inside, -below, -above});
  }
  return outside > 0 ? std::sqrt(outside) : inside;
}

bool inside_box(const Vec3& p) {
  return p.x > kLo.x && p.x < kHi.x && p.y > kLo.y && p.y < kHi.y && p.z > kLo.z && p.z < kHi.z;
}

struct BoxCase {
  std::vector<SurfaceObject> objects = {testing::box_object(kLo, kHi)};
  SurfaceIndex surfaces{objects, {0}, testing::kUnitBox, 6};
};

TEST(VertexClassification, EveryLeafCornerGetsItsRegionAndClass) {
  const BoxCase b;
  const CellTree tree = adaptive_tree(b.surfaces, 4);
  const double band = 0.07;  // leaf corners (eighths) are 0.06, 0.065, 0.085 or more from the surface
  ClassificationStats stats;
  const CornerField field = classify_leaf_corners(tree, b.surfaces, band, stats);
  EXPECT_EQ(stats.vertices, static_cast<int64_t>(field.data.size()));
  EXPECT_EQ(stats.in + stats.out + stats.boundary, stats.vertices);
  EXPECT_GT(stats.boundary, 0);
  EXPECT_GT(stats.in, 0);
  for (int32_t leaf : tree.leaves()) {
    const Cell& cell = tree.cells()[leaf];
    for (int c = 0; c < 8; ++c) {
      const Vec3 p = tree.corner_point(cell, c);
      const CornerData& d = field.at(tree.corner_key(cell, c));
      const double exact = box_distance(p, kLo, kHi);
      EXPECT_EQ(d.region, inside_box(p) ? 1 : 0);
      EXPECT_EQ(d.vclass, exact <= band ? VertexClass::Boundary : inside_box(p) ? VertexClass::In : VertexClass::Out);
      if (cell.level == tree.leaf_level()) EXPECT_NEAR(d.distance, exact, 1e-12);
    }
  }
  EXPECT_THROW(field.at(Lattice::cuboid_key({1, 1, 1})), std::out_of_range);  // an odd point is no leaf corner
}

TEST(VertexClassification, TheBandIsInclusive) {
  // Box faces at 5/16 and 11/16: the leaf corners at 1/4, 3/8, 5/8 and 3/4 are exactly 1/16 from them.
  const std::vector<SurfaceObject> objects = {testing::box_object({0.3125, 0.3125, 0.3125}, {0.6875, 0.6875, 0.6875})};
  const SurfaceIndex surfaces(objects, {0}, testing::kUnitBox, 6);
  const CellTree tree = testing::uniform_tree(4);
  ClassificationStats stats;
  const CornerField field = classify_leaf_corners(tree, surfaces, 0.0625, stats);
  EXPECT_EQ(field.at(Lattice::cuboid_key({6, 8, 8})).vclass, VertexClass::Boundary);  // 3/8: inside, 1/16 away
  EXPECT_EQ(field.at(Lattice::cuboid_key({4, 8, 8})).vclass, VertexClass::Boundary);  // 1/4: outside, 1/16 away
  EXPECT_EQ(field.at(Lattice::cuboid_key({8, 8, 8})).vclass, VertexClass::In);
  EXPECT_EQ(field.at(Lattice::cuboid_key({2, 8, 8})).vclass, VertexClass::Out);
}

TEST(ThinEdges, AWallBetweenTwoCornerPlanesIsFoundOnEveryEdgeThroughIt) {
  // A slab 0.02 thick between the corner planes z = 0.5 and 0.625 of the leaves (levels 4: leaf edge 0.125).
  const std::vector<SurfaceObject> objects = {testing::box_object({0.2, 0.2, 0.52}, {0.8, 0.8, 0.54})};
  const SurfaceIndex surfaces(objects, {0}, testing::kUnitBox, 6);
  const CellTree tree = adaptive_tree(surfaces, 4);
  ClassificationStats stats;
  const CornerField field = classify_leaf_corners(tree, surfaces, 0.01, stats);
  EXPECT_EQ(stats.in, 0);  // no corner samples the slab
  const std::vector<ThinEdge> edges = find_thin_edges(tree, surfaces, field);
  ASSERT_EQ(edges.size(), 25u);  // x, y in {0.25, ..., 0.75}
  const Lattice& lattice = tree.lattice();
  for (const ThinEdge& e : edges) {
    EXPECT_LT(lattice.key(e.a.block, e.a.p), lattice.key(e.b.block, e.b.p));
    const Vec3 a = lattice.point(e.a.block, e.a.p), b = lattice.point(e.b.block, e.b.p);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, 0.5);
    EXPECT_EQ(b.z, 0.625);
    EXPECT_TRUE(e.wall);
    EXPECT_EQ(e.object, 0);
    EXPECT_NEAR(e.width, 0.02, 1e-12);
    EXPECT_NEAR(e.at.z, 0.53, 1e-12);
  }
  const ThinParts parts = summarize_thin_parts(edges, lattice, tree.leaf_level());
  EXPECT_EQ(parts.edges, 25);
  EXPECT_EQ(parts.wall_edges, 25);
  EXPECT_EQ(parts.leaf_edge, 0.125);
  ASSERT_EQ(parts.spots.size(), 1u);  // all within 8 leaf edges of each other
  EXPECT_EQ(parts.spots[0].edges, 25);
}

struct Split {
  HexMesh mesh;
  FinalSplitStats stats;
};

Split split(const BoxCase& b, const CellTree& tree, const FinalSplitOptions& options = {}) {
  ClassificationStats cs;
  const CornerField field = classify_leaf_corners(tree, b.surfaces, 1.0 / 16, cs);
  Split s;
  s.mesh = build_final_mesh(tree, b.surfaces, field, options, s.stats);
  return s;
}

void expect_every_invariant(const HexMesh& m) {
  EXPECT_TRUE(check_hex_vertices(m).ok());
  EXPECT_TRUE(check_duplicate_vertices(m).ok());
  EXPECT_TRUE(check_unreferenced_vertices(m).ok());
  EXPECT_TRUE(check_jacobians(m).ok());
  EXPECT_TRUE(check_conformity(m, testing::kUnitBox).ok());
  EXPECT_TRUE(check_volume(m, testing::kUnitBox, 1e-9).ok());
  EXPECT_TRUE(check_hanging_nodes(m, 1e-9).ok());
  EXPECT_TRUE(check_regions(m, 1).ok());
}

TEST(FinalSplit, ABoxBecomesAValidConformingLabelledMesh) {
  const BoxCase b;
  const CellTree tree = adaptive_tree(b.surfaces, 4);
  const Split s = split(b, tree);
  expect_every_invariant(s.mesh);
  EXPECT_GT(s.stats.cut_cells, 0);
  EXPECT_GT(s.stats.plain_cells, 0);
  EXPECT_EQ(s.stats.cut_cells + s.stats.plain_cells, static_cast<int64_t>(tree.leaves().size()));
  EXPECT_EQ(s.stats.inverted_pieces, 0);
  EXPECT_FALSE(s.mesh.hanging.empty());  // adaptive, no templates: the coarse cells' faces carry hanging nodes
  // A hex's region is the side of its centre (every hex lies on one side of the interface).
  for (size_t h = 0; h < s.mesh.hexes.size(); ++h) {
    Vec3 c;
    for (uint32_t v : s.mesh.hexes[h]) c += s.mesh.vertices[v];
    c = 0.125 * c;
    if (box_distance(c, kLo, kHi) > 0.13)  // farther than a leaf edge from the surface
      EXPECT_EQ(s.mesh.region[h], inside_box(c) ? 1 : 0) << "hex " << h;
  }
}

TEST(FinalSplit, SameInputSameMeshAndUniformHasNoHangingNodes) {
  const BoxCase b;
  const CellTree tree = adaptive_tree(b.surfaces, 4);
  const Split one = split(b, tree), two = split(b, tree);
  EXPECT_EQ(one.mesh.vertices, two.mesh.vertices);
  EXPECT_EQ(one.mesh.hexes, two.mesh.hexes);
  EXPECT_EQ(one.mesh.region, two.mesh.region);

  const CellTree uniform(Lattice(testing::kUnitBox, 4), SplitMode::Uniform,
                         [](uint32_t, LatticeIndex, LatticeIndex) { return false; });
  const Split u = split(b, uniform);
  expect_every_invariant(u.mesh);
  EXPECT_TRUE(u.mesh.hanging.empty());
}

TEST(FinalSplit, MergedInteriorLeavesAreOneHexEach) {
  const BoxCase b;
  const CellTree uniform(Lattice(testing::kUnitBox, 4), SplitMode::Uniform,
                         [](uint32_t, LatticeIndex, LatticeIndex) { return false; });
  FinalSplitOptions options;
  options.merge_interior = true;
  const Split m = split(b, uniform, options), plain = split(b, uniform);
  EXPECT_GT(m.stats.merged_cells, 0);
  EXPECT_EQ(plain.mesh.hexes.size() - m.mesh.hexes.size(), 7 * size_t(m.stats.merged_cells));
  EXPECT_FALSE(m.mesh.hanging.empty());  // the merged hexes' faces carry their neighbours' nodes
  expect_every_invariant(m.mesh);
  // Adaptive: only leaves whose face and edge neighbours share their level are kept whole (else a level jump of 2).
  const CellTree adaptive = adaptive_tree(b.surfaces, 5);
  const Split a = split(b, adaptive, options);
  EXPECT_GT(a.stats.merged_cells, 0);
  expect_every_invariant(a.mesh);
}

TEST(FinalSplit, TwoSurfacesInOneCellAreANamedErrorAndCounted) {
  BoxCase b;
  // Corners at x = 0.25 lie in the first box, at x = 0.5 in the second: the leaf between them holds both.
  b.objects = {testing::box_object({0.2, 0.2, 0.2}, {0.3, 0.8, 0.8}), testing::box_object({0.45, 0.2, 0.2}, {0.8, 0.8, 0.8})};
  const SurfaceIndex two(b.objects, {0, 0}, testing::kUnitBox, 6);
  const CellTree tree = adaptive_tree(two, 3);  // leaf cells of 0.25: one cell holds corners of both boxes
  ClassificationStats cs;
  const CornerField field = classify_leaf_corners(tree, two, 0.125, cs);
  FinalSplitStats stats;
  EXPECT_THROW(build_final_mesh(tree, two, field, {}, stats), SurfacesTooClose);
  EXPECT_EQ(stats.multi_surface_cells, 1);
}

}  // namespace
}  // namespace hexref
