// Compressed adjacency lists (CSR) shared by the smoothing stages: for each vertex, the items (hexes, quads) it
// belongs to, in ascending item order. Combinatorial.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

struct Csr {
  std::vector<uint32_t> start, items;
  std::pair<const uint32_t*, const uint32_t*> of(size_t v) const {
    return {items.data() + start[v], items.data() + start[v + 1]};
  }
};

template <class Each>
Csr build_csr(size_t n, size_t m, Each each) {  // each(i, emit(v)) for i < m: item i belongs to vertices v
  Csr c;
  c.start.assign(n + 1, 0);
  for (size_t i = 0; i < m; ++i) each(i, [&](uint32_t v) { ++c.start[v + 1]; });
  for (size_t v = 0; v < n; ++v) c.start[v + 1] += c.start[v];
  c.items.resize(c.start.back());
  std::vector<uint32_t> fill(c.start.begin(), c.start.end() - 1);
  for (size_t i = 0; i < m; ++i) each(i, [&](uint32_t v) { c.items[fill[v]++] = static_cast<uint32_t>(i); });
  return c;
}

// The hexes around each vertex.
inline Csr vertex_hexes(const HexMesh& mesh) {
  return build_csr(mesh.vertices.size(), mesh.hexes.size(), [&](size_t e, auto emit) {
    for (uint32_t v : mesh.hexes[e]) emit(v);
  });
}

}  // namespace hexref
