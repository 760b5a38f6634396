// The distance fit (smooth/distance_fit.h): interface vertices beyond a distance are pulled towards their surface,
// no hex inverts, the minimum scaled Jacobian keeps its floor, and every moved vertex gets closer. The bundled
// examples have no vertex beyond tau_r after smoothing, so the fit is run on an unsmoothed mesh (raw cut points)
// with a smaller distance, which makes many vertices "far".
#include <gtest/gtest.h>

#include <algorithm>

#include "examples/generators.h"
#include "features/interface_quads.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "invariants/mesh_invariants.h"
#include "pipeline/mesh_pipeline.h"
#include "quality/jacobian.h"
#include "smooth/distance_fit.h"
#include "smooth/surface_projection.h"

namespace hexref {
namespace {

PipelineInput input_of(const std::string& name) {
  const LoadedInput loaded = prepare_objects({{name, examples::example(name)}});
  const Box3 b = domain_from_margin(loaded.objects, 0.1);
  const Vec3 c = 0.5 * (b.lo + b.hi);
  const double h = 0.5 * b.longest_side();
  return make_pipeline_input(loaded, Box3{c - Vec3{h, h, h}, c + Vec3{h, h, h}});
}

int64_t nonpositive_hexes(const HexMesh& m) {
  int64_t n = 0;
  for (size_t e = 0; e < m.hexes.size(); ++e) n += !corners_positive_exact(hex_points(m, e));
  return n;
}

struct Fitted {
  HexMesh before, after;
  DistanceFitStats stats;
  InterfaceSet iface;
  double distance = 0;
};

// group: with the group moves; then a moved vertex may be a volume vertex, and a moved interface vertex ends
// closer or within the distance; without them every moved vertex is an interface vertex that got closer.
Fitted fit(const std::string& name, int levels, double fraction_of_tau, double min_quality, bool group = false) {
  const PipelineInput in = input_of(name);
  MeshOptions o;
  o.levels = levels;
  o.smooth.steps = 0;
  o.optimise.sweeps = 0;
  o.distance_fit.passes = 0;
  o.features.enabled = false;
  const MeshResult r = run_mesh_pipeline(in, o, {});
  EXPECT_TRUE(r.ok());
  Fitted f;
  f.before = r.mesh;
  f.after = r.mesh;
  f.iface = interface_quads(r.mesh, r.parent_region);
  f.distance = fraction_of_tau * r.tolerance.rounded;
  const SurfaceIndex surfaces(in.objects, in.nesting_depth, in.domain, levels + 1);
  DistanceFitOptions options;
  options.min_quality = min_quality;
  options.group_moves = group;
  fit_interface_distance(f.after, in.domain, f.iface, {}, {}, surfaces, f.distance, options, f.stats);
  // Every vertex that moved is an interface vertex and is closer to its surface than before.
  for (size_t v = 0; v < f.after.vertices.size(); ++v) {
    if (f.after.vertices[v] == f.before.vertices[v]) continue;
    const int object = f.iface.vertex_object[v];
    if (!group) EXPECT_GE(object, 0) << "vertex " << v << " is not on the interface";
    if (object < 0) continue;
    const Vec3 a = f.after.vertices[v], b = f.before.vertices[v];
    const double after = norm(a - project_onto_surface(surfaces, object, a));
    const double before = norm(b - project_onto_surface(surfaces, object, b));
    if (group)
      EXPECT_TRUE(after < before || after <= f.distance) << "vertex " << v;
    else
      EXPECT_LT(after, before) << "vertex " << v;
  }
  return f;
}

TEST(DistanceFit, PullsFarVerticesInWithoutInvertingOrLoweringTheFloor) {
  const Fitted f = fit("two-ellipsoids", 4, 0.3, 0.3);
  ASSERT_GT(f.stats.far_before, 0);
  EXPECT_LT(f.stats.far_after, f.stats.far_before);
  EXPECT_GT(f.stats.moves_full + f.stats.moves_partial, 0);
  EXPECT_LT(f.stats.max_distance_after, f.stats.max_distance_before);
  EXPECT_EQ(nonpositive_hexes(f.after), 0);
  EXPECT_GE(minimum_scaled_jacobian(f.after), std::min(minimum_scaled_jacobian(f.before), 0.3));
  EXPECT_TRUE(check_hanging_nodes(f.after, 1e-12).ok());
}

TEST(DistanceFit, PositivityOnlyGateStillKeepsEveryHexPositive) {
  const Fitted f = fit("torus", 4, 0.2, 0);
  ASSERT_GT(f.stats.far_before, 0);
  EXPECT_LT(f.stats.far_after, f.stats.far_before);
  EXPECT_EQ(nonpositive_hexes(f.after), 0);
}

// The unsmoothed cut points of a level-4 mesh at 0.1 tau_r: many vertices cannot reach it alone (their hexes
// would invert); moving neighbours with them brings more of them in, under the same gates.
TEST(DistanceFit, GroupMovesBringInVerticesSingleMovesCannot) {
  const Fitted alone = fit("two-ellipsoids", 4, 0.1, 0.3, false);
  const Fitted carried = fit("two-ellipsoids", 4, 0.1, 0.3, true);
  ASSERT_GT(alone.stats.far_after, 0);
  EXPECT_EQ(alone.stats.moves_group, 0);
  EXPECT_GT(carried.stats.moves_group, 0);
  EXPECT_LT(carried.stats.far_after, alone.stats.far_after);
  EXPECT_LE(carried.stats.max_distance_after, alone.stats.max_distance_after);
  EXPECT_EQ(nonpositive_hexes(carried.after), 0);
  EXPECT_GE(minimum_scaled_jacobian(carried.after), std::min(minimum_scaled_jacobian(carried.before), 0.3));
  EXPECT_TRUE(check_hanging_nodes(carried.after, 1e-12).ok());
}

TEST(DistanceFit, NothingFarMeansNothingMoves) {
  const Fitted f = fit("icosphere", 4, 2.0, 0.3);
  EXPECT_EQ(f.stats.far_before, 0);
  EXPECT_EQ(f.stats.moves_full + f.stats.moves_partial + f.stats.moves_group, 0);
  EXPECT_TRUE(f.after.vertices == f.before.vertices);
}

}  // namespace
}  // namespace hexref
