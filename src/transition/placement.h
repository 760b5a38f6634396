// Transition placement (spec/transitions.md): which leaves get which template (templates.h), after the cell tree is
// final and before the final split. A leaf's refinement is read from the tree: a face is refined when the leaf
// across it is finer, an edge when a finer leaf touches it (with the 2:1 rule of the tree both are one level finer).
// A leaf whose refinement no template realises (two refined faces, a face and a foreign edge, two edges...) is
// split, the 2:1 rule restored, and the placement made again, until every leaf is realised (it ends: each round
// splits, and leaves at the deepest level have no finer neighbour). Only leaves above the deepest level get
// templates; in adaptive mode those never meet the surface (boundary cells are split to the deepest level), so
// they are one-region cells and the cut-cell split (S37) never meets a template (asserted at emission).
// Arithmetic: lattice integers only. Deterministic: leaves in the tree's order, splits in that order.
#pragma once
#include <cstdint>
#include <unordered_map>

#include "subdivide/cell_tree.h"
#include "transition/templates.h"

namespace hexref {

enum class TransitionMode { Hanging, Templates };

namespace transition {

struct PlacedTemplate {
  TemplateKind kind = TemplateKind::Plain;
  CubeSymmetry symmetry;
};

struct TransitionStats {
  int64_t edge_templates = 0, face_templates = 0;
  int64_t refined_cells = 0;  // leaves split because no template realised their refinement
  int64_t rounds = 0;         // placement rounds (1: no refinement was needed)
};

struct TransitionPlan {
  std::unordered_map<int32_t, PlacedTemplate> placed;  // cell index -> template (absent: the plain split)
  TransitionStats stats;
  const PlacedTemplate* at(int32_t cell) const {
    const auto it = placed.find(cell);
    return it == placed.end() ? nullptr : &it->second;
  }
};

// The refinement of leaf `cell` (faces and edges touched by finer leaves).
Refinement leaf_refinement(const CellTree& tree, int32_t cell);

// Places the templates, splitting leaves (and restoring 2:1) until every one is realised. The cuboid only.
TransitionPlan place_transitions(CellTree& tree);

}  // namespace transition
}  // namespace hexref
