// Properties of the Voronoi scaffold (S10-S21) on random disjoint scenes (ellipsoids, tori, star-shaped surfaces,
// boxes; property_tests/support/scene_gen.h): when it is built, it is conforming, every corner determinant is
// positive, its exact volume is the box volume and both separations hold; when it is not, the error is the named
// scaffold-failed. The invariants are recomputed here from the returned objects, not read from the report.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "scaffold/build_scaffold.h"
#include "scaffold/sample_partition.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/site_acceptance.h"
#include "support/scene_gen.h"

namespace hexref::props {
namespace {

RC_GTEST_PROP(ScaffoldProperties, DisjointScenesGiveAValidScaffold, ()) {
  const Scene scene = *gen_disjoint();
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 box = default_domain(input);
  scaffold::VoronoiScaffold s;
  try {
    s = scaffold::build_voronoi_scaffold(input.objects, box);
  } catch (const Error& e) {
    RC_ASSERT(e.kind() == ErrorKind::ScaffoldFailed);
    RC_TAG("refused");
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
  // The rounded output mesh passes the double checks of `hexref check` too.
  const HexMesh m = scaffold::to_hex_mesh(s.scaffold);
  RC_ASSERT(check_conformity(m, box).ok());
  RC_ASSERT(check_jacobians(m).ok());
  RC_TAG(std::to_string(s.sites.size()) + " sites");
}

RC_GTEST_PROP(ScaffoldProperties, SampleSeparationHoldsAfterRefinement, ()) {
  const Scene scene = *gen_disjoint();
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 box = default_domain(input);
  const scaffold::SamplePartition p = scaffold::partition_samples(input.objects, box);
  RC_ASSERT(scaffold::check_sample_separation(input.objects, p.samples, p.delaunay, box).ok());
}

}  // namespace
}  // namespace hexref::props
