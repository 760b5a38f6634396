// S42-S49 acceptance: the input's sharp edges are kept. Points every tau_r / 4 along every sharp input edge
// (features/feature_curves.h, the detection threshold) are measured against the mesh's interface edges; a kept
// crease has interface edges along it, a rounded one does not. The bound is the rounded tolerance tau_r, the
// accuracy the method promises for the interface; without feature handling the same measure must be worse, so
// the test cannot pass on a mesh that rounds its creases.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/generators.h"
#include "exact/point_triangle_distance.h"
#include "features/crease_distance.h"
#include "features/feature_curves.h"
#include "features/interface_quads.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "io/surface_readers.h"
#include "pipeline/mesh_pipeline.h"
#include "support/test_support.h"

namespace hexref {
namespace {

PipelineInput input_of(const std::string& name, const SurfaceMesh& s) {
  const LoadedInput loaded = prepare_objects({{name, s}});
  const Box3 b = domain_from_margin(loaded.objects, 0.1);
  const Vec3 c = 0.5 * (b.lo + b.hi);
  const double h = 0.5 * b.longest_side();
  return make_pipeline_input(loaded, Box3{c - Vec3{h, h, h}, c + Vec3{h, h, h}});
}

// max_over_tau: the bound on the largest distance, in units of tau_r (1: the acceptance bound); over_tau_share:
// the share of the samples allowed beyond tau_r.
void expect_creases_kept(const std::string& name, const SurfaceMesh& surface, int levels, double max_over_tau = 1,
                         TransitionMode transitions = TransitionMode::Auto, double over_tau_share = 0) {
  const PipelineInput in = input_of(name, surface);
  MeshOptions with;
  with.levels = levels;
  with.transitions = transitions;
  const MeshResult r = run_mesh_pipeline(in, with, {});
  ASSERT_TRUE(r.ok());
  const CreaseDistance kept = r.crease_distance;  // features/crease_distance.h
  MeshOptions without = with;
  without.features.enabled = false;
  const MeshResult plain = run_mesh_pipeline(in, without, {});
  const CreaseDistance rounded = plain.crease_distance;
  const double tau = r.tolerance.rounded;
  std::printf("%s level %d: %lld crease samples; distance to the interface edges / tau_r: with features max %.3f "
              "mean %.3f, without max %.3f mean %.3f\n",
              name.c_str(), levels, static_cast<long long>(kept.samples), kept.max / tau, kept.mean / tau,
              rounded.max / tau, rounded.mean / tau);
  ASSERT_GT(kept.samples, 0);
  EXPECT_LE(kept.max, max_over_tau * tau);
  EXPECT_LE(double(kept.over_tau), over_tau_share * double(kept.samples));
  EXPECT_LT(kept.mean, rounded.mean);
}

TEST(FeaturePreservation, SharpBoxCreasesLieOnInterfaceEdges) {
  expect_creases_kept("sharp-box", examples::example("sharp-box"), 6);
}

TEST(FeaturePreservation, FandiskCreasesLieOnInterfaceEdges) {
  const auto dir = testing::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is not present";
  ReadNotes notes;
  // Measured at level 6 (spec/smoothing.md has the history): with hanging nodes max 0.955 tau_r, mean 0.318; with
  // the default's templates max 0.882, mean 0.318 (without the crease fit, smooth/crease_fit.h: max 2.03, mean 0.62).
  // The acceptance bound: tau_r, every sample, in both modes.
  const SurfaceMesh fandisk = read_surface((dir / "fandisk.obj").string(), notes);
  expect_creases_kept("fandisk", fandisk, 6, 1, TransitionMode::Hanging);
  expect_creases_kept("fandisk", fandisk, 6, 1, TransitionMode::Auto);
}

// The grid search of the crease measurement returns the brute-force nearest interface edge, near the interface
// and far from it (where the ring search has to widen).
TEST(CreaseDistance, GridSearchEqualsBruteForce) {
  const PipelineInput in = input_of("sharp-box", examples::example("sharp-box"));
  MeshOptions o;
  o.levels = 4;
  const MeshResult r = run_mesh_pipeline(in, o, {});
  ASSERT_TRUE(r.ok());
  const InterfaceSet iface = interface_quads(r.mesh, r.parent_region);
  const double tau = r.tolerance.rounded;
  const InterfaceEdgeDistance grid(r.mesh, iface, tau);
  std::vector<FeatureCurves> curves;
  for (const SurfaceObject& obj : in.objects) curves.emplace_back(obj.mesh, o.features.cos_sharp, 0);
  std::vector<Vec3> points = crease_samples(curves, 0.25 * tau);
  ASSERT_GT(points.size(), 100u);
  points.push_back(in.domain.lo);
  points.push_back(0.5 * (in.domain.lo + in.domain.hi));
  for (const Vec3& p : points) {
    double brute = INFINITY;
    for (const InterfaceQuad& q : iface.quads)
      for (int i = 0; i < 4; ++i)
        brute = std::min(brute, norm(exact::closest_point_on_segment(p, r.mesh.vertices[q.v[i]],
                                                                     r.mesh.vertices[q.v[(i + 1) % 4]]) - p));
    ASSERT_NEAR(grid(p), brute, 1e-9 * tau);
  }
  EXPECT_EQ(r.crease_distance.samples, static_cast<int64_t>(points.size()) - 2);
}

TEST(FeatureCurves, ABoxHasTwelveCreasesAndEightCorners) {
  const SurfaceMesh box = examples::box({0, 0, 0}, {1, 2, 3}, 3);
  const FeatureCurves c(box, 0.9, 0.5);
  double length = 0;
  for (const FeatureSegment& s : c.segments()) length += norm(s.b - s.a);
  EXPECT_NEAR(length, 4 * (1 + 2 + 3), 1e-12);
  EXPECT_EQ(c.corners().size(), 8u);
  Vec3 q;
  ASSERT_TRUE(c.nearest_point({0.5, -0.1, -0.2}, q));
  EXPECT_NEAR(norm(q - Vec3{0.5, 0, 0}), 0, 1e-12);
  EXPECT_FALSE(c.nearest_point({0.5, 1, 1.5}, q));  // the box's centre: farther than the radius from every crease
  const int64_t k = c.nearest_corner({1.1, 2.1, 2.9});
  ASSERT_GE(k, 0);
  EXPECT_EQ(c.corners()[k], (Vec3{1, 2, 3}));
  EXPECT_EQ(c.nearest_corner({0.5, 1, 1.5}), -1);
}

}  // namespace
}  // namespace hexref
