// Paper step S34: every lattice vertex of the leaf cells is classified. Its region (the innermost object
// containing it) decides the cut of boundary cells; its class IN / OUT / BOUNDARY (|d| <= w, inclusive)
// is the paper's tolerance band, reported and used by the all-boundary rule (S36).
//
// Arithmetic: region and class are exact (SurfaceIndex); the distance magnitude is floating point and only
// feeds the face decider and the report. Parallel over vertices with results written by index:
// deterministic for any thread count.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/flat_map.h"
#include "octree/surface_index.h"
#include "subdivide/cell_tree.h"

namespace hexref {

struct CornerData {
  int32_t region = 0;
  VertexClass vclass = VertexClass::Out;
  double distance = 0;  // floating point |d|, measured at corners of leaves at a boundary leaf's level (else NaN)
};

struct CornerField {
  FlatMap<uint64_t, uint32_t, Hash64> index{~uint64_t(0)};  // lattice key -> position in `data`
  std::vector<BlockPoint> points;                 // sorted by key (one block's view of each)
  std::vector<CornerData> data;
  const CornerData& at(uint64_t key) const {
    const uint32_t* i = index.find(key);
    if (!i) throw std::out_of_range("CornerField: not a classified corner");
    return data[*i];
  }
};

struct ClassificationStats {
  int64_t vertices = 0, in = 0, out = 0, boundary = 0;
};

// band: the tolerance band at the tree's deepest level; a corner whose finest leaf is shallower gets the band
// of that level (twice per level).
CornerField classify_leaf_corners(const CellTree& tree, const SurfaceIndex& surfaces, double band,
                                  ClassificationStats& stats);

}  // namespace hexref
