// Properties of the whole mesher (RapidCheck). A failure prints the scene (showValue) and the seed; reproduce
// with RC_PARAMS="seed=<seed>" property_tests/test_properties --gtest_filter=<property>. The ctest run uses
// RC_PARAMS=max_success=20; tools/fuzz-props N runs N cases per property.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "core/error.h"
#include "input/load_input.h"
#include "support/scene_gen.h"
#include "support/surface_variants.h"

namespace hexref::props {
namespace {

std::string failed_invariants(const MeshResult& r) {
  std::string s;
  for (const auto& i : r.invariants)
    if (!i.ok()) s += i.id + (i.examples.empty() ? "" : " (" + i.examples[0].detail + ")") + "; ";
  return s;
}

std::map<int, int64_t> region_counts(const HexMesh& m) {
  std::map<int, int64_t> c;
  for (int32_t r : m.region) ++c[r];
  return c;
}

RC_GTEST_PROP(MeshProperties, ValidInputGivesAMeshWithEveryInvariant, ()) {
  const Scene scene = *gen_valid();
  const Meshed m = mesh_scene(scene, CheckLevel::Full);
  RC_TAG(scene.shapes.size());
  RC_ASSERT(failed_invariants(m.result) == std::string());
  RC_ASSERT(m.result.inverted == 0);
}

// S59: boundary merging after smoothing keeps every invariant (2:1 faces, hanging nodes at their midpoints, the
// interface topology) and never lowers the minimum scaled Jacobian (its gate, by construction).
RC_GTEST_PROP(MeshProperties, BoundaryMergingKeepsEveryInvariantAndTheMinimumScaledJacobian, ()) {
  const Scene scene = *gen_valid();
  const double angle = *rc::gen::element(0.0, 10.0, 30.0);
  const Meshed m = mesh_scene(scene, CheckLevel::Full, nullptr, -1, angle);
  const BoundaryMergeStats& bm = m.result.boundary_merge;
  RC_TAG(bm.merged > 0);
  RC_ASSERT(failed_invariants(m.result) == std::string());
  RC_ASSERT(m.result.inverted == 0);
  RC_ASSERT(bm.enabled);
  RC_ASSERT(bm.min_scaled_jacobian_after >= bm.min_scaled_jacobian_before);
  RC_ASSERT(bm.max_angle_merged <= angle);
  RC_ASSERT(bm.hanging_added == 4 * bm.merged);
}

RC_GTEST_PROP(MeshProperties, InvalidInputIsRefusedWithTheNamedKindOrRepaired, ()) {
  const BadScene bad = *gen_invalid();
  const auto kinds = expected_kinds(bad.defect);
  // On a coarse shape (a 12-triangle box) the pushed vertex's fan can fold over without meeting another triangle
  // (an embedded, if odd, surface): only fine shapes are sure to self-intersect.
  RC_PRE(bad.defect != Defect::PushVertexThrough || bad.scene.shapes[0].mesh.vertices.size() >= 40);
  RC_TAG(defect_name(bad.defect));
  try {
    const LoadedInput in = prepare_objects(files_of(bad.scene));
    // Only a flipped face may pass, and then it must have been repaired (and reported).
    RC_ASSERT(kinds.empty());
    // Consistency repair flips the smaller or the seed's opposite class (1 or n-1 triangles), then the outward pass
    // fixes the sign: the object comes back with positive volume.
    const int64_t n = static_cast<int64_t>(bad.scene.shapes[0].mesh.triangles.size());
    const int64_t flips = in.triangles_flipped_for_consistency;
    RC_ASSERT(flips == 1 || flips == n - 1);
    RC_ASSERT(in.info[0].topology.signed_volume > 0);
  } catch (const Error& e) {
    RC_ASSERT(!kinds.empty());
    RC_ASSERT(std::find(kinds.begin(), kinds.end(), e.kind()) != kinds.end());
  }
}

// Translation by whole finest cells, with the domain translated likewise (all values on the 2^-20 grid, so every
// coordinate is translated exactly): the same hexes, regions and counts.
RC_GTEST_PROP(MeshProperties, TranslationByWholeCellsKeepsTheCombinatorics, ()) {
  Scene scene = *gen_single();
  scene.levels = 3;
  const LoadedInput in = prepare_objects(files_of(scene));
  const Box3 d = dyadic_domain(in);  // power-of-two side on the 2^-4 grid: the finest cell is a power of two
  const Meshed a = mesh_scene(scene, CheckLevel::Cheap, &d);
  const double cell = std::ldexp(d.longest_side(), -a.result.tolerance.levels);
  const int i = *rc::gen::inRange(-3, 4), j = *rc::gen::inRange(-3, 4), k = *rc::gen::inRange(-3, 4);
  const Vec3 t{i * cell, j * cell, k * cell};
  Scene moved = scene;
  for (auto& s : moved.shapes)
    for (Vec3& p : s.mesh.vertices) p = p + t;
  const Box3 dm{d.lo + t, d.hi + t};
  const Meshed b = mesh_scene(moved, CheckLevel::Cheap, &dm);
  const bool same_hexes = a.result.mesh.hexes == b.result.mesh.hexes;
  const bool same_regions = a.result.mesh.region == b.result.mesh.region;
  RC_ASSERT(same_hexes);
  RC_ASSERT(same_regions);
  RC_ASSERT(a.result.mesh.vertices.size() == b.result.mesh.vertices.size());
  RC_ASSERT(a.result.mesh.hanging.size() == b.result.mesh.hanging.size());
}

RC_GTEST_PROP(MeshProperties, ScalingByAPowerOfTwoKeepsTheCombinatorics, ()) {
  Scene scene = *gen_single();
  scene.levels = 3;
  const int e = *rc::gen::inRange(-3, 4);
  Scene scaled = scene;
  for (auto& s : scaled.shapes) {
    for (Vec3& p : s.mesh.vertices) p = std::ldexp(1.0, e) * p;
    s.feature = std::ldexp(s.feature, e);  // so that the same levels are chosen
  }
  const Meshed a = mesh_scene(scene, CheckLevel::Cheap);
  const Box3 d = a.result.domain;
  const Box3 ds{std::ldexp(1.0, e) * d.lo, std::ldexp(1.0, e) * d.hi};
  const Meshed b = mesh_scene(scaled, CheckLevel::Cheap, &ds);
  const bool same_hexes = a.result.mesh.hexes == b.result.mesh.hexes;
  const bool same_regions = a.result.mesh.region == b.result.mesh.region;
  RC_ASSERT(same_hexes);
  RC_ASSERT(same_regions);
  RC_ASSERT(a.result.mesh.hanging.size() == b.result.mesh.hanging.size());
  bool scaled_vertices = a.result.mesh.vertices.size() == b.result.mesh.vertices.size();
  for (size_t v = 0; scaled_vertices && v < a.result.mesh.vertices.size(); ++v)
    scaled_vertices = std::ldexp(1.0, e) * a.result.mesh.vertices[v] == b.result.mesh.vertices[v];
  RC_ASSERT(scaled_vertices);
}

RC_GTEST_PROP(MeshProperties, TriangleOrderAndNormalDirectionDoNotMatter, ()) {
  Scene scene = *gen_valid();
  scene.levels = 3;
  const Meshed a = mesh_scene(scene, CheckLevel::Cheap);
  Scene changed = scene;
  const bool flip = *rc::gen::arbitrary<bool>();
  for (auto& s : changed.shapes) {
    auto& t = s.mesh.triangles;
    std::rotate(t.begin(), t.begin() + t.size() / 3, t.end());
    std::reverse(t.begin() + t.size() / 2, t.end());
    if (flip)
      for (Tri& x : t) std::swap(x[1], x[2]);
  }
  RC_TAG(flip ? "normals flipped" : "order permuted");
  const Meshed b = mesh_scene(changed, CheckLevel::Cheap, &a.result.domain);
  const bool same_hexes = a.result.mesh.hexes == b.result.mesh.hexes;
  const bool same_regions = a.result.mesh.region == b.result.mesh.region;
  RC_ASSERT(same_hexes);
  RC_ASSERT(same_regions);
  const bool same_vertices = a.result.mesh.vertices == b.result.mesh.vertices;
  RC_ASSERT(same_vertices);
}

// The same oriented surfaces written differently (spec/input.md, Orientation independence): each triangle's
// corners rotated at random, some or all triangles reversed as (a, b, c) -> (c, b, a) (the repair swaps the
// last two corners, so it gives back a rotation), the triangles shuffled (the first kept first: components are
// numbered by their first triangle) and the vertices renumbered. The mesh is identical bit for bit.
RC_GTEST_PROP(MeshProperties, CornerOrderFlipsAndNumberingDoNotMatter, ()) {
  Scene scene = *gen_valid();
  scene.levels = 3;
  const Meshed a = mesh_scene(scene, CheckLevel::Cheap);
  const bool inward = *rc::gen::arbitrary<bool>();
  Scene changed = scene;
  for (auto& s : changed.shapes) {
    SurfaceMesh& m = s.mesh;
    for (Tri& t : m.triangles) {
      std::rotate(t.begin(), t.begin() + *rc::gen::inRange(0, 3), t.end());
      if (inward || *rc::gen::inRange(0, 3) == 0) std::swap(t[0], t[2]);
    }
    std::mt19937 rng(*rc::gen::arbitrary<uint32_t>());
    std::shuffle(m.triangles.begin() + 1, m.triangles.end(), rng);
    testing_support::renumber_vertices(m, rng);
  }
  RC_TAG(inward ? "all inward" : "a third flipped");
  const Meshed b = mesh_scene(changed, CheckLevel::Cheap, &a.result.domain);
  const bool same_hexes = a.result.mesh.hexes == b.result.mesh.hexes;
  const bool same_regions = a.result.mesh.region == b.result.mesh.region;
  const bool same_vertices = a.result.mesh.vertices == b.result.mesh.vertices;
  RC_ASSERT(same_hexes);
  RC_ASSERT(same_regions);
  RC_ASSERT(same_vertices);
}

// Swapping axes x and y (a mirror): same counts, same regions histogram, same region volumes. Without
// smoothing: its floating-point constructions are mirror-symmetric only up to rounding, and the exact gate can
// then undo a different move, so the smoothed volumes agree only approximately.
RC_GTEST_PROP(MeshProperties, SwappingTwoAxesGivesTheMirroredMesh, ()) {
  Scene scene = *gen_single();
  scene.levels = 3;
  const Meshed a = mesh_scene(scene, CheckLevel::Cheap, nullptr, 0);
  Scene mirrored = scene;
  for (auto& s : mirrored.shapes) {
    for (Vec3& p : s.mesh.vertices) std::swap(p.x, p.y);
    for (Tri& x : s.mesh.triangles) std::swap(x[1], x[2]);  // keep the orientation outward
  }
  Box3 d = a.result.domain;
  std::swap(d.lo.x, d.lo.y);
  std::swap(d.hi.x, d.hi.y);
  const Meshed b = mesh_scene(mirrored, CheckLevel::Cheap, &d, 0);
  RC_ASSERT(a.result.mesh.hexes.size() == b.result.mesh.hexes.size());
  RC_ASSERT(a.result.mesh.vertices.size() == b.result.mesh.vertices.size());
  RC_ASSERT(a.result.mesh.hanging.size() == b.result.mesh.hanging.size());
  RC_ASSERT(region_counts(a.result.mesh) == region_counts(b.result.mesh));
  for (size_t r = 0; r < a.result.region_volumes.size(); ++r)
    RC_ASSERT(std::fabs(a.result.region_volumes[r].mesh - b.result.region_volumes[r].mesh) <=
              1e-12 * d.longest_side() * d.longest_side() * d.longest_side());
}

}  // namespace
}  // namespace hexref::props
