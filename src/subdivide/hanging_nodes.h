// Hanging nodes of the final split (paper S32, S60): with the 2:1 rule, a vertex in the middle of an edge or a face
// of a hex made whole from lattice points (a lattice box: a plain or merged cell's hex) is a hanging node; its
// constraint is that edge's midpoint (2 masters, the edge's ends) or that face's bilinear centre (4 masters, the
// face's corners in cyclic order). Only the lattice boxes' faces are searched: the coarser side of a level jump
// is a plain-split or merged cell (cut cells are at the leaf level; a transition template conforms to its finer
// neighbours by construction).
//
// Arithmetic: lattice integers and keyed lookups only.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "subdivide/lattice.h"
#include "subdivide/vertex_hash.h"

namespace hexref {

struct LatticeBox {
  uint32_t block = 0;
  LatticeIndex origin;  // corner 0, in lattice units of the block
  uint32_t size = 0;    // edge length in lattice units
};

// The hanging nodes on the boxes' faces and edges among the vertices made so far, sorted by vertex, one per
// vertex (the first found). The masters are box corners, so `vertices` holds them already.
std::vector<HangingNode> find_hanging_nodes(const std::vector<LatticeBox>& boxes, VertexHash& vertices);

}  // namespace hexref
