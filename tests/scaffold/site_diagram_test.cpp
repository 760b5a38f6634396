#include "scaffold/site_diagram.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scaffold/radial_scaffold.h"
#include "scaffold/scaffold_checks.h"

namespace hexref::scaffold {
namespace {

mpq_class total_volume(const SiteDiagram& d) {
  mpq_class sum = 0;
  for (const SiteCell& c : d.cells) sum += volume(c.polytope);
  return sum;
}

TEST(SiteDiagram, CellsPartitionTheBoxAndShareLabelledFaces) {
  const Box3 box{{0, 0, 0}, {2, 1, 1}};
  const std::vector<Site> sites = {{{0.3, 0.4, 0.5}, 0}, {{1.6, 0.5, 0.45}, 1}, {{1.0, 0.8, 0.2}, 1}};
  const SiteDiagram d = site_diagram(sites, box);
  EXPECT_EQ(total_volume(d), 2);
  EXPECT_EQ(count_degeneracies(d), 0);
  // A face of cell i labelled j has the same vertex set as the face of cell j labelled i.
  for (const SiteCell& a : d.cells)
    for (const auto& f : a.polytope.faces) {
      if (f.label < 0) continue;
      const SiteCell& b = d.cells[f.label];
      bool found = false;
      for (const auto& g : b.polytope.faces) {
        if (g.label != a.site) continue;
        found = true;
        ASSERT_EQ(g.loop.size(), f.loop.size());
        for (uint32_t v : f.loop) {
          bool same = false;
          for (uint32_t w : g.loop) same |= a.polytope.vertices[v] == b.polytope.vertices[w];
          EXPECT_TRUE(same);
        }
      }
      EXPECT_TRUE(found);
    }
}

TEST(SiteDiagram, CosphericalOctantSitesGiveEightBoxes) {
  // 8 sites on one sphere (the octant centres): the Voronoi vertex at the box centre is shared by 8 cells, yet
  // every cell is a box whose vertices have degree 3: the scaffold is 64 cubes.
  const Box3 box{{0, 0, 0}, {1, 1, 1}};
  std::vector<Site> sites;
  for (int i = 0; i < 8; ++i) sites.push_back({{i & 1 ? 0.75 : 0.25, i & 2 ? 0.75 : 0.25, i & 4 ? 0.75 : 0.25}, i});
  const SiteDiagram d = site_diagram(sites, box);
  EXPECT_EQ(count_degeneracies(d), 0);
  for (const SiteCell& c : d.cells) {
    EXPECT_EQ(volume(c.polytope), mpq_class(1, 8));
    EXPECT_EQ(c.polytope.faces.size(), 6u);
  }
  const ExactScaffold s = radial_scaffold(d, sites);
  EXPECT_EQ(s.hexes.size(), 64u);
  EXPECT_EQ(s.points.size(), 125u);
  EXPECT_TRUE(check_scaffold_conformity(s, box).ok());
  EXPECT_TRUE(check_scaffold_volume(s, box).ok());
}

TEST(SiteDiagram, BisectorThroughABoxCornerIsADegeneracy) {
  // The bisector x + y + 2z = 4 passes through the box corners (4,0,0) and (0,4,0): there the far cell has a
  // vertex on 4 faces, which the radial scaffold cannot take.
  const Box3 box{{0, 0, 0}, {4, 4, 4}};
  const std::vector<Site> sites = {{{0.75, 0.75, 0.5}, 0}, {{1.25, 1.25, 1.5}, 1}};
  const SiteDiagram d = site_diagram(sites, box);
  EXPECT_GT(count_degeneracies(d), 0);
  EXPECT_EQ(total_volume(d), 64);
  // A tiny move of one site removes it.
  const std::vector<Site> moved = {{{0.75, 0.75, 0.5}, 0}, {{1.25 + 1e-6, 1.25, 1.5}, 1}};
  EXPECT_EQ(count_degeneracies(site_diagram(moved, box)), 0);
}

TEST(SiteDiagram, RefusesSitesOutsideTheBox) {
  EXPECT_THROW(site_diagram({{{1.5, 0.5, 0.5}, 0}}, {{0, 0, 0}, {1, 1, 1}}), Error);
}

}  // namespace
}  // namespace hexref::scaffold
