#include "subdivide/cell_tree.h"
#include "core/cancel.h"

#include <array>

namespace hexref {

namespace {
// VTK corner order as lattice offsets (0/1 per axis).
constexpr std::array<std::array<int, 3>, 8> kCornerOffset = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}  // namespace

CellTree::CellTree(const Lattice& lattice, SplitMode mode, const BoxPredicate& meets_surface) : lattice_(lattice) {
  cells_.push_back(Cell{});
  refine(meets_surface, mode);
  if (mode == SplitMode::Adaptive) balance();
  collect_leaves();
}

LatticeIndex CellTree::corner(const Cell& c, int vtk_corner) const {
  const uint32_t s = size_of(c);
  const auto& o = kCornerOffset[vtk_corner];
  return {c.origin.i + o[0] * s, c.origin.j + o[1] * s, c.origin.k + o[2] * s};
}

void CellTree::split(int32_t index) {
  const uint32_t half = size_of(cells_[index]) / 2;
  const Cell parent = cells_[index];
  cells_[index].first_child = static_cast<int32_t>(cells_.size());
  for (int octant = 0; octant < 8; ++octant) {
    Cell child;
    child.level = parent.level + 1;
    child.origin = {parent.origin.i + (octant & 1) * half, parent.origin.j + ((octant >> 1) & 1) * half,
                    parent.origin.k + ((octant >> 2) & 1) * half};
    cells_.push_back(child);
  }
}

void CellTree::refine(const BoxPredicate& meets_surface, SplitMode mode) {
  // Breadth-first in creation order: deterministic.
  for (size_t index = 0; index < cells_.size(); ++index) {
    check_cancelled();  // SIGINT, SIGTERM, --time-limit (core/cancel.h)
    Cell& c = cells_[index];
    const uint32_t s = size_of(c);
    c.boundary = meets_surface(c.origin, {c.origin.i + s, c.origin.j + s, c.origin.k + s});
    if (c.level >= leaf_level()) continue;
    if (mode == SplitMode::Uniform || c.boundary) split(static_cast<int32_t>(index));
  }
}

int32_t CellTree::locate(LatticeIndex p) const {
  int32_t index = 0;
  while (!cells_[index].is_leaf()) {
    const Cell& c = cells_[index];
    const uint32_t half = size_of(c) / 2;
    const int octant = (p.i >= c.origin.i + half ? 1 : 0) | (p.j >= c.origin.j + half ? 2 : 0) |
                       (p.k >= c.origin.k + half ? 4 : 0);
    index = c.first_child + octant;
  }
  return index;
}

// 2:1 rule: a leaf at level l must not touch (by face, edge or corner) a leaf coarser than l-1.
// Processing leaves from the finest level down lets each split ripple outwards once.
void CellTree::balance() {
  const int64_t n = lattice_.n();
  for (int level = leaf_level(); level >= 2; --level) {
    for (size_t index = 0; index < cells_.size(); ++index) {
      check_cancelled();
      if (!cells_[index].is_leaf() || cells_[index].level != level) continue;
      const Cell c = cells_[index];
      const int64_t s = size_of(c);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy && !dz) continue;
            // A lattice point strictly inside the neighbour region of the same size.
            const int64_t pi = c.origin.i + dx * s + s / 2, pj = c.origin.j + dy * s + s / 2,
                          pk = c.origin.k + dz * s + s / 2;
            if (pi < 0 || pj < 0 || pk < 0 || pi >= n || pj >= n || pk >= n) continue;
            const LatticeIndex p{uint32_t(pi), uint32_t(pj), uint32_t(pk)};
            for (int32_t leaf = locate(p); cells_[leaf].level < level - 1; leaf = locate(p)) {
              split(leaf);
              ++stats_.balance_splits;
            }
          }
    }
  }
}

void CellTree::collect_leaves() {
  leaves_.clear();
  stats_ = CellTreeStats{0, 0, 0, stats_.balance_splits, std::vector<int64_t>(lattice_.levels(), 0)};
  std::vector<int32_t> stack{0};
  while (!stack.empty()) {
    const int32_t index = stack.back();
    stack.pop_back();
    const Cell& c = cells_[index];
    if (c.is_leaf()) {
      leaves_.push_back(index);
      ++stats_.leaves_per_level[c.level];
      if (c.boundary) ++stats_.boundary_leaves;
    } else {
      for (int octant = 7; octant >= 0; --octant) stack.push_back(c.first_child + octant);
    }
  }
  stats_.cells = static_cast<int64_t>(cells_.size());
  stats_.leaves = static_cast<int64_t>(leaves_.size());
}

}  // namespace hexref
