// The vertices that the position post-processing after smoothing (quality_optimisation.h, distance_fit.h) keeps
// where they are: hanging nodes and their masters (I-HANG keeps holding), vertices on the domain box (I-VOL and
// the box faces), and vertices no hex uses. Exact comparisons with the box planes; otherwise combinatorial.
#pragma once
#include <vector>

#include "core/hex_mesh.h"
#include "core/vec3.h"

namespace hexref {

inline std::vector<char> pinned_vertices(const HexMesh& mesh, const Box3& domain) {
  std::vector<char> pinned(mesh.vertices.size(), 1);
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h) pinned[v] = 0;
  for (const HangingNode& h : mesh.hanging) {
    pinned[h.vertex] = 1;
    for (int k = 0; k < h.kind; ++k) pinned[h.masters[k]] = 1;
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    for (int a = 0; a < 3; ++a)
      if (mesh.vertices[v][a] == domain.lo[a] || mesh.vertices[v][a] == domain.hi[a]) pinned[v] = 1;
  return pinned;
}

}  // namespace hexref
