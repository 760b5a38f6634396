// The vertices that the position post-processing after smoothing (quality_optimisation.h, distance_fit.h) keeps
// where they are: hanging nodes and their masters (I-HANG keeps holding), vertices on the domain box (I-VOL and
// the box faces), and vertices no hex uses. Exact comparisons with the box planes; otherwise combinatorial.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/vec3.h"

namespace hexref {

// Why a vertex is pinned; the first that applies, in this order (reports name it: smooth/worst_hex.h).
enum class Pin : uint8_t { None, Box, Hanging, Master, Unused };

inline std::vector<Pin> pin_reasons(const HexMesh& mesh, const Box3& domain) {
  std::vector<Pin> pin(mesh.vertices.size(), Pin::Unused);
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h) pin[v] = Pin::None;
  for (const HangingNode& h : mesh.hanging)
    for (int k = 0; k < h.kind; ++k)
      if (pin[h.masters[k]] != Pin::Box) pin[h.masters[k]] = Pin::Master;
  for (const HangingNode& h : mesh.hanging) pin[h.vertex] = Pin::Hanging;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    for (int a = 0; a < 3; ++a)
      if (mesh.vertices[v][a] == domain.lo[a] || mesh.vertices[v][a] == domain.hi[a]) pin[v] = Pin::Box;
  return pin;
}

inline std::vector<char> pinned_vertices(const HexMesh& mesh, const Box3& domain) {
  const std::vector<Pin> reasons = pin_reasons(mesh, domain);
  std::vector<char> pinned(reasons.size());
  for (size_t v = 0; v < reasons.size(); ++v) pinned[v] = reasons[v] != Pin::None;
  return pinned;
}

}  // namespace hexref
