// The interface of the mesh (paper S35): the quads between a hex of object k's region and a hex of its parent
// region, each with its object, oriented as a face of the object's hex (normal pointing out of the object).
//
// Arguments: a conforming hex mesh with regions (a coarse face covered through hanging nodes, S59, contributes
// its finer faces); parent_region[k] = the region just outside object k (region
// k+1). A quad between two regions that are not object and parent (impossible after S38) gets object -1.
// Arithmetic: combinatorial. Complexity: O(hexes log hexes) (a sorted face list).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

struct InterfaceQuad {
  std::array<uint32_t, 4> v{};
  int object = -1;  // 0-based
};

struct InterfaceSet {
  std::vector<InterfaceQuad> quads;
  std::vector<int32_t> vertex_object;      // per mesh vertex: its object (0-based), -1 off the interface
  std::vector<uint32_t> vertex_quad_start;  // CSR: quads around vertex v are vertex_quads[start[v] .. start[v+1])
  std::vector<uint32_t> vertex_quads;
};

InterfaceSet interface_quads(const HexMesh& mesh, const std::vector<int>& parent_region);

}  // namespace hexref
