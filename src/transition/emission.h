// Emission of a placed template (placement.h) into the final split's mesh: its points on the cell's boundary are
// lattice points (keyed like every other, so the neighbours' hexes share them), its inner points are new vertices,
// free for smoothing (neither hanging nor masters). Positions: lattice points as the lattice gives them; a point
// between lattice points (eighths of a cell of 4 lattice units) is the average of the lattice box around it.
#pragma once
#include <functional>

#include "core/hex_mesh.h"
#include "subdivide/cell_tree.h"
#include "transition/placement.h"

namespace hexref::transition {

struct TransitionSink {
  std::function<uint32_t(LatticeIndex)> lattice_vertex;  // the keyed vertex of a lattice point of the cell's block
  std::function<uint32_t(const Vec3&)> new_vertex;       // an inner vertex
  std::function<void(const Hex&)> hex;
};

void emit_template(const PlacedTemplate& placed, const CellTree& tree, const Cell& cell, const TransitionSink& sink);

}  // namespace hexref::transition
