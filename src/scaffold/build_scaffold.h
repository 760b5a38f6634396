// The Voronoi scaffold for several disjoint objects (paper 3.1-3.2, S10-S21; spec/scaffold.md):
//   1. the Voronoi partition of the surface samples with the exact separation check and sampling refinement
//      (sample_partition.h);
//   2. the simplified diagram: the Voronoi diagram of a few sites S*, one per object to start with, each an
//      interior maximum of the distance to the samples (an inner Voronoi vertex of the sample diagram, the
//      largest-radius one, inside the object by exact parity);
//   3. the acceptance test A(S*) (site_acceptance.h) and the lateral split: a cell failing C-SEP' gets a new site,
//      the inner maximum nearest the foreign triangle (its pole), inside the cell when there is one; the diagram is
//      recomputed, at most `max_sites` sites in all;
//   4. degeneracies (site_diagram.h count_degeneracies) resolved by a deterministic perturbation of the sites,
//      re-checked, at most `max_perturbations` times;
//   5. the radial scaffold (radial_scaffold.h) with STAR as half-spaces on the centre: a cell with no valid
//      centre is diagnosed (site_choice.h: empty star kernel, star kernel disjoint from K(C), or empty K(C)) and
//      gets a new site strictly inside it (a pole or a point under a back-facing triangle, a cut just beyond its
//      surface patch, or its vertex average); then the invariants (scaffold_checks.h).
// Every bound hit throws Error(ScaffoldFailed) with the cell or triangle at fault.
//
// Arithmetic: decisions exact (see each part); candidate positions are rounded doubles.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/invariant_report.h"
#include "core/surface.h"
#include "scaffold/radial_scaffold.h"
#include "scaffold/site_diagram.h"

namespace hexref::scaffold {

struct ScaffoldOptions {
  int max_sites = 400;
  int max_sample_rounds = 10;
  int max_perturbations = 8;
  std::function<void(const std::string&)> progress;  // optional: one line per stage and iteration
};

struct ScaffoldStats {
  int64_t samples = 0, samples_added = 0, delaunay_tets = 0, cospherical_facets = 0;
  int sample_rounds = 0;
  int iterations = 0;        // diagrams built for A(S*)
  int lateral_splits = 0;    // sites inserted after the first one per object (for C-SEP' or STAR)
  int centre_splits = 0;     // sites inserted into cells that had no valid radial centre (S20)
  int exterior_sites = 0;    // of those, sites strictly outside every object (site_choice.h)
  int perturbations = 0;     // degeneracy perturbations applied
  int64_t degeneracies_seen = 0;
  std::vector<int> sites_per_object;
  int centres_site = 0, centres_vertex_average = 0, centres_kernel = 0;
  int64_t exact_clips = 0;
};

struct VoronoiScaffold {
  std::vector<Site> sites;
  SiteDiagram diagram;
  ExactScaffold scaffold;
  ScaffoldStats stats;
  std::vector<InvariantReport> invariants;  // I-SEP-SAMPLES, I-SEP-SITES, I-STAR, I-SCAF-*
  bool ok() const {
    for (const auto& r : invariants)
      if (!r.ok()) return false;
    return true;
  }
};

// Precondition: validated, outward-oriented, pairwise disjoint objects inside `box`. Throws Error(ScaffoldFailed)
// when an object lies inside another (the partition separates side-by-side objects only) or a bound is hit.
VoronoiScaffold build_voronoi_scaffold(const std::vector<SurfaceObject>& objects, const Box3& box,
                                       const ScaffoldOptions& options = {});

}  // namespace hexref::scaffold
