// The split-site choice for cells without a valid centre (site_choice.h): the diagnosis on hand-made cells, and a
// generated input that the former choice (a pole anywhere, a 400-plane cap on the kernel search) could not
// build within 200 sites.
#include "scaffold/site_choice.h"

#include <gtest/gtest.h>

#include <cmath>

#include "examples/generators.h"
#include "invariants/mesh_invariants.h"
#include "scaffold/block_shaping.h"
#include "scaffold/build_scaffold.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/scaffold_output.h"
#include "scaffold/site_acceptance.h"
#include "scaffold_support.h"

namespace hexref::scaffold {
namespace {

using testing::domain_of;
using testing::objects_of;

const Box3 kUnit{{0, 0, 0}, {1, 1, 1}};

SiteCell unit_cell() { return site_diagram({{{0.5, 0.5, 0.5}, 0}}, kUnit).cells[0]; }

TEST(SiteChoice, OpposingHalfSpacesGiveAnEmptyStarKernel) {
  // x < 0.2 and x > 0.8 at once: no centre sees both triangles front-facing; x > 0.5 and x < 0.4 at once: none
  // sees those two back-facing. Together no centre sees all four from one side.
  const SiteCell cell = unit_cell();
  const QPoint ex = to_q({1, 0, 0}), minus_ex = to_q({-1, 0, 0});
  const std::vector<QPlane> star = {{ex, mpq_class(1, 5)}, {minus_ex, mpq_class(-4, 5)}, {ex, mpq_class(1, 2)},
                                    {minus_ex, mpq_class(-2, 5)}};
  EXPECT_EQ(diagnose_cell(cell.polytope, star, to_q({0.5, 0.5, 0.5}), {}).trouble, CellTrouble::Star);
}

TEST(SiteChoice, APatchSeenFromOutsideIsNotAStarFailure) {
  // x < 0.2 and x > 0.8: empty front-facing, but every centre with 0.2 < x < 0.8 sees both from behind.
  const SiteCell cell = unit_cell();
  const std::vector<QPlane> star = {{to_q({1, 0, 0}), mpq_class(1, 5)}, {to_q({-1, 0, 0}), mpq_class(-4, 5)}};
  EXPECT_NE(diagnose_cell(cell.polytope, star, to_q({0.5, 0.5, 0.5}), {}).trouble, CellTrouble::Star);
}

TEST(SiteChoice, StarKernelAwayFromTheCentreKernelIsAConflict) {
  // The patch wants its centre in the corner x, y, z < 0.05; the cube's hexes want it near the middle.
  const SiteCell cell = unit_cell();
  const std::vector<QPlane> star = {{to_q({1, 0, 0}), mpq_class(1, 20)}, {to_q({0, 1, 0}), mpq_class(1, 20)},
                                    {to_q({0, 0, 1}), mpq_class(1, 20)}};
  const QPoint site = to_q({0.02, 0.02, 0.02});
  SplitContext context;
  context.patch = {{0.01, 0.01, 0.01}, {0.05, 0.01, 0.01}, {0.01, 0.05, 0.01}};
  const CellDiagnosis d = diagnose_cell(cell.polytope, star, site, context);
  ASSERT_EQ(d.trouble, CellTrouble::Conflict);
  ASSERT_TRUE(d.far_end_cut);
  EXPECT_TRUE(strictly_inside(cell, d.split_point));
  // The old site keeps every patch vertex: each is strictly nearer to it than to the new site.
  const QPlane nearer_site = bisector(site, d.split_point);
  for (const Vec3& x : context.patch) EXPECT_LT(sgn(nearer_site.value(to_q(x))), 0);
}

TEST(SiteChoice, SiteRegionIsExact) {
  const auto objects = objects_of({examples::icosphere({0, 0, 0}, 0.5, 1), examples::icosphere({2, 0, 0}, 0.5, 1)});
  EXPECT_EQ(site_region(objects, {0, 0, 0}), 0);
  EXPECT_EQ(site_region(objects, {2, 0.01, 0}), 1);
  EXPECT_EQ(site_region(objects, {1, 0, 0}), -1);
}

TEST(SiteChoice, CoarseThickToriBuildWithEveryInvariant) {
  // Two coarse, thick, tilted tori side by side (the property test's hardest shapes): before the split sites were
  // taken inside the failing cell this ran into the 200-site bound (scaffold-failed). It also needs the check of
  // the scaffold rounded to doubles (one perturbation here).
  const auto objects = testing::coarse_thick_tori();
  const VoronoiScaffold s = build_voronoi_scaffold(objects, domain_of(objects), testing::traced());
  for (const auto& r : s.invariants) EXPECT_TRUE(r.ok()) << r.id;
  EXPECT_EQ(s.invariants.size(), 7u);
  // Recomputed here rather than read from the builder: both separations and the star test.
  EXPECT_TRUE(check_site_separation(objects, s.diagram, s.sites).ok());
  EXPECT_TRUE(check_star(objects, s.diagram, s.sites, s.scaffold.centres).ok());
  for (const Site& site : s.sites) EXPECT_EQ(site_region(objects, site.position), site.exterior ? -1 : site.object);
  // The scaffold rounded to doubles keeps every corner positive; once shaped (what the meshing uses) every block
  // is certified valid on the whole block.
  EXPECT_TRUE(check_block_corners(to_hex_mesh(s.scaffold)).ok());
  EXPECT_TRUE(meshing_blocks(s.scaffold, domain_of(objects), {}).shaped_jacobians.ok());
  EXPECT_GE(s.stats.sites_per_object[0], 3);  // a torus is never star-shaped from one point
}

TEST(SiteChoice, ToriAcrossANarrowGapBuildWithEveryInvariant) {
  // Two tori 0.01 apart: before a C-SEP' split went just under the foreign triangle the loop hit the 200-site bound
  // with 12 cells failing, the first a separation failure (measured, 32 s); now about 40 sites.
  const auto objects = objects_of({examples::torus({0, 0, 0}, 1.0, 0.3, 24, 12), examples::torus({2.61, 0, 0}, 1.0, 0.3, 24, 12)});
  const VoronoiScaffold s = build_voronoi_scaffold(objects, domain_of(objects), testing::traced());
  for (const auto& r : s.invariants) EXPECT_TRUE(r.ok()) << r.id;
  EXPECT_TRUE(check_site_separation(objects, s.diagram, s.sites).ok());
  EXPECT_TRUE(check_star(objects, s.diagram, s.sites, s.scaffold.centres).ok());
  for (const Site& site : s.sites) EXPECT_EQ(site_region(objects, site.position), site.exterior ? -1 : site.object);
  EXPECT_TRUE(check_block_corners(to_hex_mesh(s.scaffold)).ok());
  // The raw radial blocks may be invalid inside (measured: one here, det J = -1.2e-6 near an edge, with every
  // corner positive); the shaping must leave every block certified valid.
  const MeshingBlocks blocks = meshing_blocks(s.scaffold, domain_of(objects), {});
  EXPECT_TRUE(blocks.shaped_jacobians.ok()) << (blocks.shaped_jacobians.examples.empty() ? "" : blocks.shaped_jacobians.examples[0].detail);
  EXPECT_LT(s.sites.size(), 100u);
  // The report counts the cells whose centre sees the patch from outside its object (none here: the C-SEP' split
  // is what this input needed).
  int back_facing = 0;
  for (int8_t view : s.scaffold.centre_view) back_facing += view < 0;
  EXPECT_EQ(scaffold_json(s)["patches_seen_from_outside"].get<int>(), back_facing);
}

}  // namespace
}  // namespace hexref::scaffold
