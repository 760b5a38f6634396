// The vertices that the position post-processing after smoothing (quality_optimisation.h, distance_fit.h) keeps
// where they are: hanging nodes and their masters (I-HANG keeps holding), vertices on the domain box (I-VOL and
// the box faces), and vertices no hex uses. Exact comparisons with the box planes; otherwise combinatorial.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/vec3.h"

namespace hexref {

// The box planes p lies on: bit a set when p[a] is the box's lower or upper bound (exact comparisons). 7: a box
// corner, two bits: a box edge, one: a box face.
inline uint8_t box_planes(const Vec3& p, const Box3& domain) {
  uint8_t on = 0;
  for (int a = 0; a < 3; ++a)
    if (p[a] == domain.lo[a] || p[a] == domain.hi[a]) on |= uint8_t(1u << a);
  return on;
}

// Why a vertex is pinned; the last that applies wins, in this order: Box, Master, Hanging (so a hanging node or
// master on the box is named by its constraint, which keeps it even where a box vertex may slide; reports name
// it: smooth/worst_hex.h).
enum class Pin : uint8_t { None, Box, Hanging, Master, Unused };

inline std::vector<Pin> pin_reasons(const HexMesh& mesh, const Box3& domain) {
  std::vector<Pin> pin(mesh.vertices.size(), Pin::Unused);
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h) pin[v] = Pin::None;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (box_planes(mesh.vertices[v], domain)) pin[v] = Pin::Box;
  for (const HangingNode& h : mesh.hanging)
    for (int k = 0; k < h.kind; ++k) pin[h.masters[k]] = Pin::Master;
  for (const HangingNode& h : mesh.hanging) pin[h.vertex] = Pin::Hanging;
  return pin;
}

inline std::vector<char> pinned_vertices(const HexMesh& mesh, const Box3& domain) {
  const std::vector<Pin> reasons = pin_reasons(mesh, domain);
  std::vector<char> pinned(reasons.size());
  for (size_t v = 0; v < reasons.size(); ++v) pinned[v] = reasons[v] != Pin::None;
  return pinned;
}

}  // namespace hexref
