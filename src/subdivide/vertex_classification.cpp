#include "subdivide/vertex_classification.h"
#include "core/cancel.h"

#include "core/parallel.h"
#include "core/progress.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexref {

CornerField classify_leaf_corners(const CellTree& tree, const SurfaceIndex& surfaces, double band,
                                  ClassificationStats& stats) {
  CornerField field;
  std::vector<uint64_t> keys;
  keys.reserve(tree.leaves().size() * 2);
  for (int32_t leaf : tree.leaves())
    for (int c = 0; c < 8; ++c) keys.push_back(tree.corner_key(tree.cells()[leaf], c));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  field.points.resize(keys.size());
  field.data.resize(keys.size());
  field.index.reserve(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    const uint64_t k = keys[i];
    field.points[i] = {0, {uint32_t(k >> 42), uint32_t((k >> 21) & 0x1fffff), uint32_t(k & 0x1fffff)}};  // cuboid
    field.index.try_emplace(k, static_cast<uint32_t>(i));
  }
  if (tree.lattice().multi_block())  // a hex scaffold's keys are not coordinates: the view of the first leaf met
    for (auto it = tree.leaves().rbegin(); it != tree.leaves().rend(); ++it) {
      const Cell& cell = tree.cells()[*it];
      for (int c = 0; c < 8; ++c) field.points[*field.index.find(tree.corner_key(cell, c))] = {cell.block, tree.corner(cell, c)};
    }
  // Distances feed only the face decider and the snapping of cells at a boundary cell's level: measure them at
  // the corners of leaves as fine as the coarsest boundary leaf or finer (the nearest-triangle search is slow far
  // from the surface); the others stay NaN, which no snap accepts. Each corner's band is that of the finest leaf
  // at it, and not coarser than the coarsest boundary leaf's (the band halves with each level: tolerance.h).
  const int boundary_level = tree.stats().coarsest_boundary_level();
  const int coarsest = boundary_level < 0 ? tree.leaf_level() : boundary_level;
  std::vector<uint8_t> needs_distance(keys.size(), 0);
  std::vector<uint8_t> finest(keys.size(), uint8_t(coarsest));
  for (int32_t leaf : tree.leaves()) {
    const Cell& cell = tree.cells()[leaf];
    if (cell.level < coarsest) continue;
    for (int c = 0; c < 8; ++c) {
      const uint32_t i = *field.index.find(tree.corner_key(cell, c));
      needs_distance[i] = 1;
      finest[i] = std::max(finest[i], cell.level);
    }
  }
  const Lattice& lattice = tree.lattice();
  Progress progress("classifying vertices", keys.size());
  parallel_for(IndexRange(0, keys.size(), 256), [&](const IndexRange& r) {
    check_cancelled();  // TBB cancels the other chunks and rethrows here
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3 p = lattice.point(field.points[i].block, field.points[i].p);
      CornerData& d = field.data[i];
      d.region = surfaces.region_of(p);
      const Sign s = surfaces.compare_distance(p, std::ldexp(band, tree.leaf_level() - finest[i]));
      d.vclass = s != Sign::Positive ? VertexClass::Boundary : (d.region != 0 ? VertexClass::In : VertexClass::Out);
      d.distance = needs_distance[i] ? surfaces.distance(p) : std::numeric_limits<double>::quiet_NaN();
    }
    progress.advance(r.size());
  });
  stats.vertices = static_cast<int64_t>(keys.size());
  for (const CornerData& d : field.data) {
    if (d.vclass == VertexClass::Boundary) ++stats.boundary;
    else if (d.vclass == VertexClass::In) ++stats.in;
    else ++stats.out;
  }
  return field;
}

}  // namespace hexref
