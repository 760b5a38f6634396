#include "scaffold/radial_scaffold.h"

#include <gtest/gtest.h>

#include "scaffold/scaffold_checks.h"

namespace hexref::scaffold {
namespace {

const Box3 kUnit{{0, 0, 0}, {1, 1, 1}};

TEST(RadialScaffold, CubeWithCentreGivesEightCubes) {
  const SiteDiagram d = site_diagram({{{0.5, 0.5, 0.5}, 0}}, kUnit);
  const ExactScaffold s = radial_scaffold(d, {{{0.5, 0.5, 0.5}, 0}});
  ASSERT_EQ(s.hexes.size(), 8u);
  EXPECT_EQ(s.points.size(), 27u);
  EXPECT_EQ(s.centre_kind[0], CentreKind::Site);
  for (const Hex& h : s.hexes) {
    std::array<QPoint, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = s.points[h[i]];
    EXPECT_EQ(trilinear_volume(c), mpq_class(1, 8));
  }
  EXPECT_TRUE(check_scaffold_conformity(s, kUnit).ok());
  EXPECT_TRUE(check_scaffold_jacobians(s).ok());
  EXPECT_TRUE(check_scaffold_volume(s, kUnit).ok());
}

TEST(RadialScaffold, TetrahedronGivesFourHexes) {
  // Side 3, so that every face centroid is a double and stays exactly on its face (they are rounded).
  ConvexPolytope tet = box_polytope({{0, 0, 0}, {3, 3, 3}});
  clip(tet, QPlane{{1, 1, 1}, 3}, 0);
  const CellHexes h = radial_hexes(tet, vertex_average(tet.vertices));
  EXPECT_EQ(h.hexes.size(), 4u);
  EXPECT_TRUE(all_corners_positive(h));
  mpq_class sum = 0;
  for (const Hex& x : h.hexes) {
    std::array<QPoint, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = h.points[x[i]];
    sum += trilinear_volume(c);
  }
  EXPECT_EQ(sum, mpq_class(9, 2));
}

TEST(RadialScaffold, SiteNearACornerFallsBackToTheVertexAverage) {
  // From (0.1, 0.1, 0.1) the centre corner of the hex at the origin is on the wrong side of the plane of its
  // three face centres (x + y + z = 1): the site inverts it, the cell's vertex average does not.
  const std::vector<Site> sites = {{{0.1, 0.1, 0.1}, 0}};
  const CellHexes at_site = radial_hexes(site_diagram(sites, kUnit).cells[0].polytope, to_q(sites[0].position));
  EXPECT_FALSE(all_corners_positive(at_site));
  const ExactScaffold s = radial_scaffold(site_diagram(sites, kUnit), sites);
  EXPECT_EQ(s.centre_kind[0], CentreKind::VertexAverage);
  EXPECT_TRUE(check_scaffold_jacobians(s).ok());
}

TEST(TrilinearVolume, NonPlanarHexHasTheIntegralOfItsJacobian) {
  // A unit cube with corner 6 lifted by 1/2: the faces through corner 6 are not planar. x = identity +
  // uvw (0, 0, 1/2), so det J = 1 + uv/2 and the exact volume is 1 + 1/8.
  std::array<QPoint, 8> c = {QPoint{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_EQ(trilinear_volume(c), 1);
  c[6].z = mpq_class(3, 2);
  EXPECT_EQ(trilinear_volume(c), mpq_class(9, 8));
}

TEST(ScaffoldChecks, CatchInvertedMissingAndDuplicated) {
  const std::vector<Site> sites = {{{0.25, 0.5, 0.5}, 0}, {{0.75, 0.5, 0.5}, 1}};
  const ExactScaffold good = radial_scaffold(site_diagram(sites, kUnit), sites);
  ASSERT_TRUE(check_scaffold_conformity(good, kUnit).ok());
  ASSERT_TRUE(check_scaffold_volume(good, kUnit).ok());
  ExactScaffold inverted = good;
  auto& h = inverted.hexes[3];
  std::swap(h[1], h[3]);
  std::swap(h[5], h[7]);
  EXPECT_FALSE(check_scaffold_jacobians(inverted).ok());
  EXPECT_FALSE(check_scaffold_conformity(inverted, kUnit).ok());
  ExactScaffold missing = good;
  missing.hexes.pop_back();
  EXPECT_FALSE(check_scaffold_conformity(missing, kUnit).ok());
  EXPECT_FALSE(check_scaffold_volume(missing, kUnit).ok());
  ExactScaffold duplicated = good;
  duplicated.points.push_back(duplicated.points[0]);
  EXPECT_FALSE(check_scaffold_conformity(duplicated, kUnit).ok());
  ExactScaffold repeated = good;
  repeated.hexes[0][1] = repeated.hexes[0][0];
  EXPECT_FALSE(check_scaffold_hexes(repeated).ok());
}

}  // namespace
}  // namespace hexref::scaffold
