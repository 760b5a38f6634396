// Small hand-built inputs for the unit tests of the final split's parts (subdivide/final_split.h and the files it
// is made of): a box object, a cuboid lattice on the unit box and a corner field whose regions and distances the
// test chooses.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "core/surface.h"
#include "support/box_object.h"
#include "subdivide/cell_tree.h"
#include "subdivide/vertex_classification.h"

namespace hexref::testing {

inline const Box3 kUnitBox{{0, 0, 0}, {1, 1, 1}};

inline CellTree uniform_tree(int levels) {
  return CellTree(Lattice(kUnitBox, levels), SplitMode::Uniform, [](uint32_t, LatticeIndex, LatticeIndex) { return false; });
}

// A corner field over the leaf corners of a cuboid tree with the data `at` chooses (in key order, as
// classify_leaf_corners lays it out).
inline CornerField hand_field(const CellTree& tree, const std::function<CornerData(LatticeIndex)>& at) {
  std::vector<uint64_t> keys;
  for (int32_t leaf : tree.leaves())
    for (int c = 0; c < 8; ++c) keys.push_back(tree.corner_key(tree.cells()[leaf], c));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  CornerField field;
  for (size_t i = 0; i < keys.size(); ++i) {
    const uint64_t k = keys[i];
    const LatticeIndex p{uint32_t(k >> 42), uint32_t((k >> 21) & 0x1fffff), uint32_t(k & 0x1fffff)};
    field.index.try_emplace(k, static_cast<uint32_t>(i));
    field.points.push_back({0, p});
    field.data.push_back(at(p));
  }
  return field;
}

inline uint64_t key_of(uint32_t i, uint32_t j, uint32_t k) { return Lattice::cuboid_key({i, j, k}); }

}  // namespace hexref::testing
