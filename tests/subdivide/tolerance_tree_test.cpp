// S27 tolerance rounding, S30/S32/S33 cell tree: splitting counts, the 2:1 rule, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "subdivide/cell_tree.h"
#include "subdivide/midpoint_subdivision.h"
#include "subdivide/tolerance.h"
#include "exact/predicates.h"

namespace hexref {
namespace {

TEST(Tolerance, InventoryTable) {
  // The table of S27 on a domain of longest side 1.
  EXPECT_EQ(round_tolerance(0.01, 1, ToleranceRounding::Linear, 20).levels, 7);
  EXPECT_EQ(round_tolerance(0.0115, 1, ToleranceRounding::Linear, 20).levels, 7);
  EXPECT_EQ(round_tolerance(0.0115, 1, ToleranceRounding::Log, 20).levels, 6);
  EXPECT_EQ(round_tolerance(0.012, 1, ToleranceRounding::Linear, 20).levels, 6);
  EXPECT_EQ(round_tolerance(0.012, 1, ToleranceRounding::Log, 20).levels, 6);
  EXPECT_EQ(round_tolerance(3 * std::ldexp(1.0, -8), 1, ToleranceRounding::Linear, 20).levels, 7);  // tie -> finer
  EXPECT_EQ(round_tolerance(0.015, 1, ToleranceRounding::Floor, 20).levels, 7);
  const RoundedTolerance r = round_tolerance(0.8, 64, ToleranceRounding::Linear, 20);  // 0.8/64 = 0.0125 -> 2^-6
  EXPECT_EQ(r.levels, 6);
  EXPECT_EQ(r.rounded, 1.0);
  EXPECT_EQ(r.requested, 0.8);
}

TEST(Tolerance, RefusesNonsense) {
  EXPECT_THROW(round_tolerance(0, 1, ToleranceRounding::Linear, 20), Error);
  EXPECT_THROW(round_tolerance(-1, 1, ToleranceRounding::Linear, 20), Error);
  EXPECT_THROW(round_tolerance(NAN, 1, ToleranceRounding::Linear, 20), Error);
  EXPECT_THROW(round_tolerance(1e-9, 1, ToleranceRounding::Linear, 20), Error);  // needs 30 levels
}

Lattice unit_lattice(int levels) { return Lattice(Box3{{0, 0, 0}, {1, 1, 1}}, levels); }

TEST(CellTree, UniformSplitsEverythingToTheLeafLevel) {
  const CellTree tree(unit_lattice(4), SplitMode::Uniform, [](uint32_t, LatticeIndex, LatticeIndex) { return false; });
  EXPECT_EQ(tree.stats().leaves, 512);  // 8^(levels-1)
  for (int32_t leaf : tree.leaves()) EXPECT_EQ(tree.cells()[leaf].level, 3);
}

// A "surface" that meets only boxes touching the point (0.3, 0.3, 0.3) (lattice-free position).
TEST(CellTree, AdaptiveRefinesOnlyBoundaryCellsAndKeepsTwoToOne) {
  const Lattice lattice = unit_lattice(7);
  const Vec3 p{0.3, 0.3, 0.3};
  const CellTree tree(lattice, SplitMode::Adaptive, [&](uint32_t, LatticeIndex lo, LatticeIndex hi) {
    const Vec3 a = lattice.cuboid_point(lo), b = lattice.cuboid_point(hi);
    return a.x <= p.x && p.x <= b.x && a.y <= p.y && p.y <= b.y && a.z <= p.z && p.z <= b.z;
  });
  int deepest = 0;
  for (int32_t leaf : tree.leaves()) deepest = std::max<int>(deepest, tree.cells()[leaf].level);
  EXPECT_EQ(deepest, 6);
  EXPECT_LT(tree.stats().leaves, 512);  // far fewer than uniform (8^6 = 262144)
  // 2:1: every leaf's 26 neighbours (by a probe point one unit outside each face/edge/corner) differ by <= 1 level.
  const int64_t n = lattice.n();
  for (int32_t leaf : tree.leaves()) {
    const Cell& c = tree.cells()[leaf];
    const int64_t s = tree.size_of(c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int64_t q[3] = {c.origin.i + (dx < 0 ? -1 : dx > 0 ? s : s / 2), c.origin.j + (dy < 0 ? -1 : dy > 0 ? s : s / 2),
                                c.origin.k + (dz < 0 ? -1 : dz > 0 ? s : s / 2)};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) continue;
          const Cell& other = tree.cells()[tree.locate({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})];
          EXPECT_LE(std::abs(int(other.level) - int(c.level)), 1);
        }
  }
  // Leaves tile the domain: their volumes (in lattice units) sum to n^3.
  int64_t volume = 0;
  for (int32_t leaf : tree.leaves()) volume += std::pow(tree.size_of(tree.cells()[leaf]), 3);
  EXPECT_EQ(volume, n * n * n);
}

// Boundary cells at several depths: a plane z = 0.3 and a point (0.8, 0.8, 0.8); the depth function asks for level 5
// only in the cells touching x = 0, level 3 elsewhere. The cut-cell rule carries level 5 along the whole plane
// (its boundary cells are face-connected); the point, far from it, keeps level 3.
TEST(CellTree, ADeeperSpotRipplesAlongItsSurfaceOnly) {
  const Lattice lattice = unit_lattice(6);
  const Vec3 p{0.8, 0.8, 0.8};
  const auto meets = [&](uint32_t, LatticeIndex lo, LatticeIndex hi) {
    const Vec3 a = lattice.cuboid_point(lo), b = lattice.cuboid_point(hi);
    const bool plane = a.z <= 0.3 && 0.3 <= b.z;
    const bool point = a.x <= p.x && p.x <= b.x && a.y <= p.y && p.y <= b.y && a.z <= p.z && p.z <= b.z;
    return plane || point;
  };
  const CellTree tree(lattice, SplitMode::Adaptive, meets,
                      [](uint32_t, LatticeIndex lo, LatticeIndex) { return lo.i == 0 ? 5 : 3; });
  const int64_t n = lattice.n();
  int plane_leaves = 0, point_leaves = 0;
  for (int32_t leaf : tree.leaves()) {
    const Cell& c = tree.cells()[leaf];
    if (!c.boundary) continue;
    const Vec3 a = lattice.cuboid_point(c.origin);
    const bool plane = a.z < 0.5;
    EXPECT_EQ(c.level, plane ? 5 : 3) << (plane ? "plane" : "point") << " leaf at " << a.x << " " << a.y << " " << a.z;
    ++(plane ? plane_leaves : point_leaves);
    // No leaf across a face or an edge is finer (probed one lattice unit outside each face and edge middle).
    const int64_t s = tree.size_of(c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int away = std::abs(dx) + std::abs(dy) + std::abs(dz);
          if (away == 0 || away == 3) continue;
          const int64_t q[3] = {c.origin.i + (dx < 0 ? -1 : dx > 0 ? s : s / 2), c.origin.j + (dy < 0 ? -1 : dy > 0 ? s : s / 2),
                                c.origin.k + (dz < 0 ? -1 : dz > 0 ? s : s / 2)};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) continue;
          EXPECT_LE(tree.cells()[tree.locate({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})].level, c.level);
        }
  }
  EXPECT_EQ(plane_leaves, 32 * 32 * 1);  // z = 0.3 lies inside one layer of level-5 cells
  EXPECT_GE(point_leaves, 1);
  EXPECT_GT(tree.stats().boundary_deepened, 0);
  EXPECT_EQ(tree.stats().coarsest_boundary_level(), 3);
  EXPECT_EQ(tree.stats().finest_boundary_level(), 5);
}

TEST(CellTree, LocateFindsTheContainingLeaf) {
  const Lattice lattice = unit_lattice(5);
  const CellTree tree(lattice, SplitMode::Adaptive, [](uint32_t, LatticeIndex lo, LatticeIndex) { return lo.i == 0 && lo.j == 0 && lo.k == 0; });
  for (uint32_t i = 0; i < lattice.n(); i += 3)
    for (uint32_t j = 0; j < lattice.n(); j += 5)
      for (uint32_t k = 0; k < lattice.n(); k += 7) {
        const Cell& c = tree.cells()[tree.locate({i, j, k})];
        ASSERT_TRUE(c.is_leaf());
        const uint32_t s = tree.size_of(c);
        EXPECT_TRUE(c.origin.i <= i && i < c.origin.i + s && c.origin.j <= j && j < c.origin.j + s && c.origin.k <= k &&
                    k < c.origin.k + s);
      }
}

TEST(Lattice, FarSideIsTheDomainBoundExactly) {
  const Lattice l(Box3{{-0.1, 0.2, 0.3}, {0.7, 1.1, 1.9}}, 9);
  EXPECT_EQ(l.cuboid_point({512, 512, 512}).x, 0.7);
  EXPECT_EQ(l.cuboid_point({512, 512, 512}).z, 1.9);
  EXPECT_EQ(l.cuboid_point({0, 0, 0}).y, 0.2);
  for (uint32_t i = 0; i < 512; ++i) EXPECT_LT(l.coordinate(0, i), l.coordinate(0, i + 1));  // monotone
}

// Midpoint subdivision of a cube is the 2x2x2 split; of a tetrahedron, Eppstein's 4 hexes (S20).
TEST(MidpointSubdivision, CubeAndTetrahedron) {
  std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  PolyhedronFaces cube;
  for (const auto& f : kHexFaces) cube.faces.push_back({uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]), uint32_t(f[3])});
  auto add = [&](Vec3 p) { x.push_back(p); return uint32_t(x.size() - 1); };
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edges;
  DerivedPoints pts;
  PolyhedronFaces* current = &cube;
  pts.edge_point = [&](uint32_t a, uint32_t b) {
    auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = edges.find(key);
    if (it != edges.end()) return it->second;
    return edges[key] = add(0.5 * (x[a] + x[b]));
  };
  std::map<size_t, uint32_t> faces;
  pts.face_point = [&](size_t f) {
    auto it = faces.find(f);
    if (it != faces.end()) return it->second;
    Vec3 s;
    for (uint32_t v : current->faces[f]) s += x[v];
    return faces[f] = add((1.0 / current->faces[f].size()) * s);
  };
  pts.centre = add({0.5, 0.5, 0.5});
  std::vector<Hex> hexes;
  midpoint_subdivide(cube, pts, hexes);
  ASSERT_EQ(hexes.size(), 8u);
  std::set<uint32_t> used;
  for (const Hex& h : hexes) {
    for (int c = 0; c < 8; ++c) {
      const auto& n = kCornerNeighbours[c];
      EXPECT_EQ(exact::orient3d(x[h[c]], x[h[n[0]]], x[h[n[1]]], x[h[n[2]]]), Sign::Positive);
    }
    used.insert(h.begin(), h.end());
  }
  EXPECT_EQ(used.size(), 27u);  // the 3x3x3 lattice

  // Regular-ish tetrahedron, faces counter-clockwise from outside.
  x = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  edges.clear();
  faces.clear();
  PolyhedronFaces tet{{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
  current = &tet;
  pts.centre = add({0.25, 0.25, 0.25});
  hexes.clear();
  midpoint_subdivide(tet, pts, hexes);
  ASSERT_EQ(hexes.size(), 4u);
  for (const Hex& h : hexes)
    for (int c = 0; c < 8; ++c) {
      const auto& n = kCornerNeighbours[c];
      EXPECT_EQ(exact::orient3d(x[h[c]], x[h[n[0]]], x[h[n[1]]], x[h[n[2]]]), Sign::Positive);
    }
}

TEST(MidpointSubdivision, RefusesAVertexOfDegreeFour) {
  // A square pyramid: the apex has degree 4.
  PolyhedronFaces pyramid{{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}};
  DerivedPoints pts;
  pts.edge_point = [](uint32_t, uint32_t) { return 0u; };
  pts.face_point = [](size_t) { return 0u; };
  std::vector<Hex> hexes;
  EXPECT_THROW(midpoint_subdivide(pyramid, pts, hexes), Error);
}

}  // namespace
}  // namespace hexref
