// Properties of the Voronoi scaffold (S10-S21) on random sets of 2-3 disjoint ellipsoids and tori, randomly rotated
// and placed in separate slots (props::placed): when it is built, it is conforming, every corner determinant is
// positive, its exact volume is the box volume and both separations hold; when it is not (the site bound, kept low
// here so that ctest stays fast), the error is the named scaffold-failed. The invariants are recomputed here from the
// returned objects, not read from the builder's report.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "examples/generators.h"
#include "scaffold/build_scaffold.h"
#include "scaffold/sample_partition.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/site_acceptance.h"
#include "support/scene_gen.h"

namespace hexref::props {
namespace {

rc::Gen<Shape> gen_ellipsoid_or_torus() {
  return rc::gen::oneOf(
      rc::gen::apply(
          [](double rx, double ry, double rz, int sub) {
            Shape sh;
            sh.mesh = examples::ellipsoid({}, {rx, ry, rz}, sub);
            sh.description = "ellipsoid radii (" + std::to_string(rx) + ", " + std::to_string(ry) + ", " +
                             std::to_string(rz) + ") subdiv " + std::to_string(sub);
            return sh;
          },
          rc::gen::map(rc::gen::inRange(25, 51), [](int v) { return v / 100.0; }),
          rc::gen::map(rc::gen::inRange(25, 51), [](int v) { return v / 100.0; }),
          rc::gen::map(rc::gen::inRange(25, 51), [](int v) { return v / 100.0; }), rc::gen::inRange(1, 3)),
      rc::gen::apply(
          [](int R100, int f100, int nu, int nv) {
            Shape sh;
            const double R = R100 / 100.0, r = R * f100 / 100.0;
            sh.mesh = examples::torus({}, R, r, nu, nv);
            sh.description = "torus R " + std::to_string(R) + " r " + std::to_string(r) + " segments " +
                             std::to_string(nu) + "x" + std::to_string(nv);
            return sh;
          },
          rc::gen::inRange(35, 46), rc::gen::inRange(30, 46), rc::gen::inRange(10, 17), rc::gen::inRange(6, 10)));
}

// 2-3 shapes in slots 1.25 apart (each fits in a ball of radius 0.55 + 0.02: disjoint by construction).
rc::Gen<Scene> gen_ellipsoids_and_tori() {
  return rc::gen::mapcat(rc::gen::inRange(2, 4), [](int n) {
    return rc::gen::map(rc::gen::container<std::vector<std::tuple<Shape, int, int, int, int>>>(
                            n, rc::gen::tuple(gen_ellipsoid_or_torus(), rc::gen::inRange(0, 314), rc::gen::inRange(-100, 101),
                                              rc::gen::inRange(-100, 101), rc::gen::inRange(10, 101))),
                        [](const std::vector<std::tuple<Shape, int, int, int, int>>& parts) {
                          Scene sc;
                          for (size_t i = 0; i < parts.size(); ++i) {
                            const auto& [shape, angle, ax, ay, az] = parts[i];
                            sc.shapes.push_back(placed(shape, angle / 100.0, {ax / 100.0, ay / 100.0, az / 100.0},
                                                       {1.25 * i + 0.011, 0.017 * i, 0.003}));
                          }
                          return sc;
                        });
  });
}

RC_GTEST_PROP(ScaffoldProperties, DisjointScenesGiveAValidScaffold, ()) {
  const Scene scene = *gen_ellipsoids_and_tori();
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 box = default_domain(input);
  scaffold::VoronoiScaffold s;
  scaffold::ScaffoldOptions options;
  options.max_sites = 24;
  try {
    s = scaffold::build_voronoi_scaffold(input.objects, box, options);
  } catch (const Error& e) {
    RC_ASSERT(e.kind() == ErrorKind::ScaffoldFailed);
    const std::string what = e.what();
    RC_TAG("refused: " + what.substr(0, what.find(')') + 1));
    return;
  }
  RC_ASSERT(s.ok());
  RC_ASSERT(scaffold::check_scaffold_hexes(s.scaffold).ok());
  RC_ASSERT(scaffold::check_scaffold_conformity(s.scaffold, box).ok());
  RC_ASSERT(scaffold::check_scaffold_jacobians(s.scaffold).ok());
  RC_ASSERT(scaffold::check_scaffold_volume(s.scaffold, box).ok());
  RC_ASSERT(scaffold::check_site_separation(input.objects, s.diagram, s.sites).ok());
  RC_ASSERT(scaffold::check_star(input.objects, s.diagram, s.sites, s.scaffold.centres).ok());
  // Every object has a site and every cell's site is strictly inside its object.
  for (int n : s.stats.sites_per_object) RC_ASSERT(n >= 1);
  RC_ASSERT(s.stats.sites_per_object.size() == input.objects.size());
  // The rounded output mesh passes the double checks of `hexref check` too: conformity and positive corners as
  // rounded (the raw radial blocks can be invalid inside; the shaped ones, which are written and meshed, are
  // certified: ScaffoldMeshProperties.SideBySideScenesOnTheirVoronoiScaffoldKeepEveryInvariant).
  const HexMesh m = scaffold::to_hex_mesh(s.scaffold);
  RC_ASSERT(check_conformity(m, box).ok());
  RC_ASSERT(scaffold::check_block_corners(m).ok());
  RC_TAG(std::to_string(s.sites.size()) + " sites");
}

RC_GTEST_PROP(ScaffoldProperties, SampleSeparationHoldsAfterRefinement, ()) {
  const Scene scene = *gen_ellipsoids_and_tori();
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 box = default_domain(input);
  const scaffold::SamplePartition p = scaffold::partition_samples(input.objects, box);
  RC_ASSERT(scaffold::check_sample_separation(input.objects, p.samples, p.delaunay, box).ok());
}

}  // namespace
}  // namespace hexref::props
