// Copies of a surface that describe the same oriented geometry, for metamorphic tests (orientation
// independence): the vertices renumbered at random.
#pragma once
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/surface.h"

namespace hexref::testing_support {

template <class Rng>
void renumber_vertices(SurfaceMesh& m, Rng& rng) {
  std::vector<uint32_t> to(m.vertices.size());
  std::iota(to.begin(), to.end(), 0u);
  std::shuffle(to.begin(), to.end(), rng);
  std::vector<Vec3> v(m.vertices.size());
  for (size_t i = 0; i < to.size(); ++i) v[to[i]] = m.vertices[i];
  m.vertices = v;
  for (Tri& t : m.triangles)
    for (uint32_t& k : t) k = to[k];
}

}  // namespace hexref::testing_support
