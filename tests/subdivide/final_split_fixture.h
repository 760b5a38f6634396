// Small hand-built inputs for the unit tests of the final split's parts (subdivide/final_split.h and the files it
// is made of): a box object, a cuboid lattice on the unit box and a corner field whose regions and distances the
// test chooses.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "core/surface.h"
#include "subdivide/cell_tree.h"
#include "subdivide/vertex_classification.h"

namespace hexref::testing {

// The box lo..hi as 12 outward triangles.
inline SurfaceObject box_object(const Vec3& lo, const Vec3& hi) {
  SurfaceObject o;
  o.file = "box";
  for (int c = 0; c < 8; ++c) o.mesh.vertices.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  const std::array<std::array<uint32_t, 4>, 6> quads = {
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& q : quads) {
    o.mesh.triangles.push_back({q[0], q[1], q[2]});
    o.mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  for (size_t t = 0; t < o.mesh.triangles.size(); ++t) o.source_triangle.push_back(static_cast<int64_t>(t));
  for (size_t v = 0; v < o.mesh.vertices.size(); ++v) o.source_vertex.push_back(static_cast<int64_t>(v));
  return o;
}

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
