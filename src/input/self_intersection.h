// Exact detection of intersecting triangles (paper step S2/S7: objects are embedded, disjoint surfaces).
//
// Arithmetic: CGAL's Exact_predicates_inexact_constructions_kernel (filtered predicates, exact fallback).
// Two triangles that share a vertex or an edge by index are tested for any further contact; all other pairs
// are tested for any contact at all (touching counts as intersecting).
// Complexity: O(n log n + k) with CGAL's box intersection.
#pragma once
#include <cstdint>
#include <vector>

#include "core/surface.h"

namespace hexref {

struct TrianglePair {
  int64_t a = 0, b = 0;  // triangle indices into the mesh given, a < b
};

// Returns at most `max_pairs` intersecting pairs, sorted. Precondition: finite coordinates, no degenerate
// triangles, every triangle's three indices distinct.
std::vector<TrianglePair> find_intersecting_triangles(const SurfaceMesh& mesh, size_t max_pairs);

}  // namespace hexref
