// The Delaunay triangulation of the surface samples (paper S11), through CGAL behind a plain interface so that
// only sample_delaunay_cgal.cpp includes CGAL.
//
// Arithmetic: CGAL Exact_predicates_inexact_constructions_kernel: every combinatorial decision (the
// triangulation, the co-spherical test) is exact; circumcentres are rounded constructions (exact rationals, rounded
// once, for a sliver whose rounded determinant vanishes), used only as candidate sites whose every use is then
// decided exactly.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace hexref::scaffold {

struct DelaunayTet {
  std::array<uint32_t, 4> samples;  // sample indices
  Vec3 circumcentre;                // rounded construction: the Voronoi vertex dual to this tet (finite)
  double radius2 = 0;               // squared distance from circumcentre to samples[0] (double)
};

struct SampleDelaunay {
  std::vector<std::vector<uint32_t>> neighbours;  // per sample: its Delaunay neighbours, sorted (finite only)
  std::vector<DelaunayTet> tets;                  // the finite tetrahedra
  int64_t cospherical_facets = 0;  // interior facets whose two tets share a circumsphere (exact insphere = 0)
  int64_t duplicate_samples = 0;   // samples at the position of an earlier one (they have no cell)
};

// Precondition: finite coordinates. Samples that do not span 3 dimensions give an empty result (no neighbours).
SampleDelaunay delaunay_of_samples(const std::vector<Vec3>& samples);

}  // namespace hexref::scaffold
