// Crease fit (smooth/crease_fit.h; issue 4): on generated sharp inputs whose creases are oblique to the lattice
// (a rotated box: convex creases; a rotated L-prism: a concave one too), where the cut-cell interface chamfers
// every crease, the fit brings the interface edges within tau_r of every crease sample; it never lowers the
// mesh's minimum scaled Jacobian (measured just before and after it), no hex inverts, the
// interface stays within the accuracy bound, and the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.h"
#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref {
namespace {

// Rotation about the unit axis (1, 2, 3)/|.| by `angle` (Rodrigues), then a shift off dyadic values.
SurfaceMesh rotated(SurfaceMesh s, double angle) {
  const Vec3 k = (1.0 / std::sqrt(14.0)) * Vec3{1, 2, 3};
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Vec3& p : s.vertices) p = c * p + sn * cross(k, p) + (1 - c) * dot(k, p) * k + Vec3{0.013, 0.021, 0.007};
  return s;
}

// An L-shaped prism (a unit square with one quarter cut away, extruded), its faces split into triangles: along
// the extrusion five convex creases and one concave one (at the reflex corner of the L), twelve around the caps.
SurfaceMesh l_prism() {
  const std::vector<std::array<double, 2>> outline = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
  SurfaceMesh s;
  const int n = static_cast<int>(outline.size());
  for (double z : {-0.5, 0.5})
    for (const auto& [x, y] : outline) s.vertices.push_back({x - 0.5, y - 0.5, z});
  for (int i = 0; i < n; ++i) {  // the sides, outward (the outline runs counter-clockwise)
    const uint32_t a = i, b = (i + 1) % n, c = b + n, d = a + n;
    s.triangles.push_back({a, b, c});
    s.triangles.push_back({a, c, d});
  }
  // The caps: the L as two convex quads (0 1 2 3 and 0 3 4 5), bottom facing -z, top +z.
  for (const auto& q : std::vector<std::array<uint32_t, 4>>{{0, 1, 2, 3}, {0, 3, 4, 5}}) {
    s.triangles.push_back({q[0], q[2], q[1]});
    s.triangles.push_back({q[0], q[3], q[2]});
    s.triangles.push_back({q[0] + n, q[1] + n, q[2] + n});
    s.triangles.push_back({q[0] + n, q[2] + n, q[3] + n});
  }
  return s;
}

PipelineInput input_of(const SurfaceMesh& s) {
  const LoadedInput loaded = prepare_objects({{"sharp", s}});
  const Box3 b = domain_from_margin(loaded.objects, 0.1);
  const Vec3 c = 0.5 * (b.lo + b.hi);
  const double h = 0.5 * b.longest_side();
  return make_pipeline_input(loaded, Box3{c - Vec3{h, h, h}, c + Vec3{h, h, h}});
}

struct Run {
  MeshResult with, without;
};

Run mesh_both(const SurfaceMesh& s, int levels) {
  const PipelineInput in = input_of(s);
  MeshOptions o;
  o.levels = levels;
  Run r{run_mesh_pipeline(in, o, {}), {}};
  o.crease_fit.rounds = 0;
  r.without = run_mesh_pipeline(in, o, {});
  return r;
}

void expect_creases_fitted(const Run& r, const char* name) {
  ASSERT_TRUE(r.with.ok());
  ASSERT_TRUE(r.without.ok());
  const double tau = r.with.tolerance.rounded;
  const CreaseDistance& a = r.with.crease_distance;
  const CreaseDistance& b = r.without.crease_distance;
  std::printf("%s: crease distance / tau_r with the fit mean %.3f max %.3f, without mean %.3f max %.3f; min SJ "
              "%.4f / %.4f; %lld moves in %d rounds\n",
              name, a.mean / tau, a.max / tau, b.mean / tau, b.max / tau, r.with.min_scaled_jacobian,
              r.without.min_scaled_jacobian,
              static_cast<long long>(r.with.crease_fit.moves_full + r.with.crease_fit.moves_partial),
              r.with.crease_fit.rounds_performed);
  ASSERT_GT(a.samples, 0);
  EXPECT_GT(b.max, tau);  // the input is hard: without the fit some crease samples are farther than tau_r
  EXPECT_LE(a.max, tau);
  EXPECT_LT(a.mean, 0.75 * b.mean);
  EXPECT_EQ(a.over_tau, 0);
  // The fit never lowers the mesh's minimum, nor does the lift after it (the two runs' final minima are not
  // comparable: the lift starts from different meshes).
  EXPECT_GE(r.with.crease_fit.min_scaled_jacobian_after, r.with.crease_fit.min_scaled_jacobian_before);
  EXPECT_GE(r.with.min_scaled_jacobian, r.with.crease_fit.min_scaled_jacobian_after);
  EXPECT_EQ(r.with.inverted, 0);
  EXPECT_LE(r.with.max_distance_mesh_to_surface, std::max(tau, r.without.max_distance_mesh_to_surface));
}

TEST(CreaseFit, RotatedBoxCreasesWithinTolerance) {
  expect_creases_fitted(mesh_both(rotated(examples::box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, 2), 0.7), 5),
                        "rotated box level 5");
}

TEST(CreaseFit, RotatedLPrismCreasesWithinTolerance) {
  expect_creases_fitted(mesh_both(rotated(l_prism(), 0.4), 5), "rotated L-prism level 5");
}

TEST(CreaseFit, SameResultForAnyThreadCount) {
  const PipelineInput in = input_of(rotated(l_prism(), 0.4));
  MeshOptions o;
  o.levels = 5;
  MeshResult one, two;
  {
    const ThreadLimit limit(1);
    one = run_mesh_pipeline(in, o, {});
  }
  {
    const ThreadLimit limit(2);
    two = run_mesh_pipeline(in, o, {});
  }
  ASSERT_GT(one.crease_fit.moves_full + one.crease_fit.moves_partial, 0);
  ASSERT_EQ(one.mesh.vertices.size(), two.mesh.vertices.size());
  for (size_t v = 0; v < one.mesh.vertices.size(); ++v) ASSERT_EQ(one.mesh.vertices[v], two.mesh.vertices[v]) << v;
}

}  // namespace
}  // namespace hexref
