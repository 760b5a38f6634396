#include "scaffold/build_scaffold.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "examples/generators.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/site_acceptance.h"
#include "scaffold_support.h"

namespace hexref::scaffold {
namespace {

using testing::domain_of;
using testing::objects_of;

using testing::traced;

void expect_all_invariants(const VoronoiScaffold& s) {
  for (const auto& r : s.invariants) EXPECT_TRUE(r.ok()) << r.id << ": " << (r.examples.empty() ? "" : r.examples[0].detail);
  EXPECT_EQ(s.invariants.size(), 7u);
}

TEST(VoronoiScaffold, TwoEllipsoidsOneSiteEach) {
  const auto objects = objects_of({examples::example("two-ellipsoids")});
  const Box3 box = domain_of(objects);
  const VoronoiScaffold s = build_voronoi_scaffold(objects, box, traced());
  expect_all_invariants(s);
  ASSERT_EQ(s.stats.sites_per_object.size(), 2u);
  EXPECT_EQ(s.stats.sites_per_object[0], 1);  // convex objects far apart: one critical point each
  EXPECT_EQ(s.stats.sites_per_object[1], 1);
  size_t vertices = 0;
  for (const SiteCell& c : s.diagram.cells) vertices += c.polytope.vertices.size();
  EXPECT_EQ(s.scaffold.hexes.size(), vertices);  // one hex per cell vertex
}

TEST(VoronoiScaffold, TorusNeedsLateralSplits) {
  // From any single point the torus surface is not star-shaped: the builder must add sites (S19).
  const auto objects = objects_of({examples::torus({0.013, 0.021, 0.007}, 1.0, 0.3, 24, 12),
                                   examples::icosphere({2.2, 0.1, 0.05}, 0.5, 2)});
  ScaffoldOptions o = traced();
  if (std::getenv("SCAFFOLD_MAX_SITES")) o.max_sites = std::atoi(std::getenv("SCAFFOLD_MAX_SITES"));
  const VoronoiScaffold s = build_voronoi_scaffold(objects, domain_of(objects), o);
  expect_all_invariants(s);
  EXPECT_GE(s.stats.sites_per_object[0], 3);
  EXPECT_GT(s.stats.lateral_splits, 0);
}

TEST(VoronoiScaffold, GridAlignedCubesInDegeneratePosition) {
  // Grid-aligned cubes: their samples are co-spherical in many ways (exact insphere = 0 in the sample
  // triangulation) and the box is symmetric about them; the result must still pass every invariant.
  const auto objects = objects_of({examples::box({-1, -0.5, -0.5}, {-0.25, 0.5, 0.5}, 2),
                                   examples::box({0.25, -0.5, -0.5}, {1, 0.5, 0.5}, 2)});
  const Box3 box{{-2, -2, -2}, {2, 2, 2}};
  const VoronoiScaffold s = build_voronoi_scaffold(objects, box, traced());
  expect_all_invariants(s);
  EXPECT_GT(s.stats.cospherical_facets, 0);
}

TEST(VoronoiScaffold, StarTestFailsFromABadCentre) {
  // The exact star test sees a back-facing triangle: a torus seen from its centre hole.
  const auto objects = objects_of({examples::torus({0, 0, 0}, 1.0, 0.3, 16, 8)});
  const Box3 box{{-2, -2, -2}, {2, 2, 2}};
  const std::vector<Site> sites = {{{1.0, 0.0, 0.0}, 0}};
  const SiteDiagram d = site_diagram(sites, box);
  EXPECT_TRUE(check_site_separation(objects, d, sites).ok());
  EXPECT_FALSE(check_star(objects, d, sites, {to_q(sites[0].position)}).ok());
}

TEST(VoronoiScaffold, StarAcceptsAPatchSeenWhollyFromOutside) {
  // A unit sphere split by the bisector of a site at its centre and one above it, outside: the cap in the upper
  // cell is all back-facing from (0, 0, 1.5) (it needs z > 2/3 and the cell starts at 0.75): STAR holds (one
  // crossing per ray, inwards). From (0, 0, 1.1) the cell starts at 0.55 and the cap between 0.55 and 0.91 faces
  // the centre: mixed, STAR fails.
  const auto objects = objects_of({examples::icosphere({0, 0, 0}, 1.0, 3)});
  const Box3 box{{-2, -2, -2}, {2, 2, 2}};
  for (const double h : {1.5, 1.1}) {
    const std::vector<Site> sites = {{{0, 0, 0}, 0}, {{0, 0, h}, 0, true}};
    const SiteDiagram d = site_diagram(sites, box);
    const InvariantReport star = check_star(objects, d, sites, {to_q(sites[0].position), to_q(sites[1].position)});
    EXPECT_EQ(star.ok(), h == 1.5) << h;
    if (h == 1.1) EXPECT_NE(star.examples.front().detail.find("cell 1"), std::string::npos);
  }
}

TEST(VoronoiScaffold, ForeignTriangleInACellBreaksSeparation) {
  const auto objects = objects_of({examples::icosphere({-1, 0, 0}, 0.5, 1), examples::icosphere({1, 0, 0}, 0.5, 1)});
  const Box3 box{{-2, -2, -2}, {2, 2, 2}};
  // Both sites near the first sphere: the bisector cuts through it.
  const std::vector<Site> sites = {{{-1.2, 0, 0}, 0}, {{-0.8, 0.01, 0}, 1}};
  EXPECT_FALSE(check_site_separation(objects, site_diagram(sites, box), sites).ok());
}

TEST(VoronoiScaffold, NestedObjectsAreRefused) {
  const auto objects = objects_of({examples::icosphere({0, 0, 0}, 1, 2), examples::icosphere({0.01, 0.02, 0.03}, 0.4, 1)});
  try {
    build_voronoi_scaffold(objects, domain_of(objects));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ScaffoldFailed);
  }
}

TEST(VoronoiScaffold, SiteBoundIsAClearError) {
  const auto objects = objects_of({examples::torus({0.013, 0.021, 0.007}, 1.0, 0.3, 24, 12),
                                   examples::icosphere({2.2, 0.1, 0.05}, 0.5, 2)});
  ScaffoldOptions o = traced();
  o.max_sites = 2;
  try {
    build_voronoi_scaffold(objects, domain_of(objects), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ScaffoldFailed);
    EXPECT_NE(std::string(e.what()).find("S19"), std::string::npos);
  }
}

}  // namespace
}  // namespace hexref::scaffold
