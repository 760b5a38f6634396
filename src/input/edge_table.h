// The undirected edges of a triangle mesh, each with the triangles that use it. Integer work only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/surface.h"

namespace hexref {

struct EdgeUse {
  uint32_t lo = 0, hi = 0;  // the edge's vertices, lo < hi
  uint32_t triangle = 0;
  uint8_t slot = 0;         // the triangle's edge (t[slot], t[(slot+1)%3])
  bool forward = false;     // the triangle runs lo -> hi
};

// Uses sorted by (lo, hi, triangle, slot); edge g is uses[begin[g], begin[g+1]).
struct EdgeTable {
  std::vector<EdgeUse> uses;
  std::vector<size_t> begin;
  size_t edge_count() const { return begin.empty() ? 0 : begin.size() - 1; }
  size_t uses_of(size_t g) const { return begin[g + 1] - begin[g]; }
  const EdgeUse& use(size_t g, size_t k) const { return uses[begin[g] + k]; }
};

// Triangles with a repeated index contribute no use for their zero-length edge.
EdgeTable build_edge_table(const SurfaceMesh& mesh);

}  // namespace hexref
