// Metamorphic identity (spec/input.md, Orientation independence; issue 18 item 5): a copy of a surface with a
// third of its triangles flipped, all of them inward, every triangle's corners rotated, the triangles shuffled
// or the vertices renumbered is the same oriented surface once repaired, so `hexref mesh` must write the same
// .hex byte for byte. The flips reverse a triangle as (a, b, c) -> (c, b, a), so that the repair (which swaps
// the last two corners) gives back a rotation of the original, not the original corner sequence.
#include <algorithm>
#include <functional>
#include <numeric>
#include <random>

#include "examples/generators.h"
#include "io/surface_writers.h"
#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

void reverse_triangle(Tri& t) { std::swap(t[0], t[2]); }

SurfaceMesh third_flipped(SurfaceMesh m) {
  // Every third triangle from the first: the orientation repair's seed is flipped, so the repair also turns the
  // whole object round.
  for (size_t i = 0; i < m.triangles.size(); i += 3) reverse_triangle(m.triangles[i]);
  return m;
}

SurfaceMesh all_inward(SurfaceMesh m) {
  for (Tri& t : m.triangles) reverse_triangle(t);
  return m;
}

SurfaceMesh corners_rotated(SurfaceMesh m) {
  for (Tri& t : m.triangles) std::rotate(t.begin(), t.begin() + 1, t.end());
  return m;
}

// The first triangle stays first, so that the objects keep their numbering (components are numbered in order
// of their first triangle).
SurfaceMesh triangles_shuffled(SurfaceMesh m) {
  std::mt19937 rng(7);
  std::shuffle(m.triangles.begin() + 1, m.triangles.end(), rng);
  return m;
}

SurfaceMesh vertices_renumbered(SurfaceMesh m) {
  std::vector<uint32_t> to(m.vertices.size());
  std::iota(to.begin(), to.end(), 0u);
  std::mt19937 rng(11);
  std::shuffle(to.begin(), to.end(), rng);
  std::vector<Vec3> v(m.vertices.size());
  for (size_t i = 0; i < to.size(); ++i) v[to[i]] = m.vertices[i];
  m.vertices = std::move(v);
  for (Tri& t : m.triangles)
    for (uint32_t& k : t) k = to[k];
  return m;
}

struct Variant {
  const char* name;
  std::function<SurfaceMesh(SurfaceMesh)> make;
};

const Variant kVariants[] = {{"third-flipped", third_flipped},
                             {"all-inward", all_inward},
                             {"corners-rotated", corners_rotated},
                             {"triangles-shuffled", triangles_shuffled},
                             {"vertices-renumbered", vertices_renumbered}};

struct Case {
  std::string example;
  std::string levels;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.example << " (levels " << c.levels << ")"; }

class OrientationIndependence : public ::testing::TestWithParam<Case> {};

std::string mesh_hex(const fs::path& dir, const std::string& name, const SurfaceMesh& surface, const Case& c) {
  const fs::path in = dir / (name + ".off"), out = dir / (name + ".hex");
  write_surface(in.string(), surface);
  const MeshRun run = mesh_run({in.string()}, out, {"--levels", c.levels});
  EXPECT_EQ(run.result.exit_code, 0) << name << ": " << run.result.output;
  return read_text(out);
}

TEST_P(OrientationIndependence, RepairedCopiesGiveTheIdenticalHexFile) {
  const Case c = GetParam();
  const fs::path dir = scratch_dir("orientation-independence-" + c.example);
  const SurfaceMesh original = examples::example(c.example);
  const std::string expected = mesh_hex(dir, "original", original, c);
  ASSERT_FALSE(expected.empty());
  for (const Variant& v : kVariants) {
    const SurfaceMesh copy = v.make(original);
    ASSERT_NE(copy.triangles, original.triangles) << v.name << " changed nothing";
    EXPECT_TRUE(mesh_hex(dir, v.name, copy, c) == expected) << v.name << ": the .hex differs from the original's";
  }
}

// torus: curved, its cut points and projections are rounded constructions (it failed before the canonical form:
// 205 of 3,693 vertices differed at level 4 with every stage after the cut points off, up to 0.026 with the
// defaults). sharp-box: creases and corners (feature detection, capture and the crease fit). two-ellipsoids: two
// side-by-side objects, meshed on their Voronoi scaffold (its samples and sites follow the vertex and triangle
// order).
INSTANTIATE_TEST_SUITE_P(Examples, OrientationIndependence,
                         ::testing::Values(Case{"torus", "4"}, Case{"sharp-box", "4"}, Case{"two-ellipsoids", "4"}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string n = i.param.example;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace hexref::testing
