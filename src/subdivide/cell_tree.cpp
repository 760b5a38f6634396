#include "subdivide/cell_tree.h"
#include "core/cancel.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <utility>

namespace hexref {

namespace {
// VTK corner order as lattice offsets (0/1 per axis).
constexpr std::array<std::array<int, 3>, 8> kCornerOffset = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}  // namespace

CellTree::CellTree(const Lattice& lattice, SplitMode mode, BoxPredicate meets_surface, DepthFunction boundary_depth)
    : lattice_(lattice), meets_surface_(std::move(meets_surface)), boundary_depth_(std::move(boundary_depth)) {
  const uint32_t n = lattice.n();
  for (uint32_t b = 0; b < lattice.blocks(); ++b) {  // roots first: cells_[b] is block b's root
    Cell root;
    root.block = b;
    root.boundary = meets_surface_(b, {0, 0, 0}, {n, n, n});
    cells_.push_back(root);
  }
  refine(mode);
  if (mode == SplitMode::Adaptive) balance();
  collect_leaves();
}

LatticeIndex CellTree::corner(const Cell& c, int vtk_corner) const {
  const uint32_t s = size_of(c);
  const auto& o = kCornerOffset[vtk_corner];
  return {c.origin.i + o[0] * s, c.origin.j + o[1] * s, c.origin.k + o[2] * s};
}

// A child of a cell whose closed box misses the surface misses it too (the test is exact): only a boundary
// cell's children are tested.
void CellTree::split(int32_t index) {
  const uint32_t half = size_of(cells_[index]) / 2;
  const Cell parent = cells_[index];
  cells_[index].first_child = static_cast<int32_t>(cells_.size());
  for (int octant = 0; octant < 8; ++octant) {
    Cell child;
    child.block = parent.block;
    child.level = parent.level + 1;
    child.origin = {parent.origin.i + (octant & 1) * half, parent.origin.j + ((octant >> 1) & 1) * half,
                    parent.origin.k + ((octant >> 2) & 1) * half};
    if (parent.boundary)
      child.boundary = meets_surface_(child.block, child.origin,
                                      {child.origin.i + half, child.origin.j + half, child.origin.k + half});
    cells_.push_back(child);
  }
}

int CellTree::boundary_depth(const Cell& c) const {
  if (!boundary_depth_) return leaf_level();
  const uint32_t s = size_of(c);
  return std::min(leaf_level(), boundary_depth_(c.block, c.origin, {c.origin.i + s, c.origin.j + s, c.origin.k + s}));
}

void CellTree::refine(SplitMode mode) {
  // Breadth-first in creation order: deterministic.
  for (size_t index = 0; index < cells_.size(); ++index) {
    check_cancelled();  // SIGINT, SIGTERM, --time-limit (core/cancel.h)
    const Cell& c = cells_[index];
    if (c.level >= leaf_level()) continue;
    if (mode == SplitMode::Uniform || (c.boundary && c.level < boundary_depth(c))) split(static_cast<int32_t>(index));
  }
}

int CellTreeStats::coarsest_boundary_level() const {
  for (size_t l = 0; l < boundary_leaves_per_level.size(); ++l)
    if (boundary_leaves_per_level[l]) return static_cast<int>(l);
  return -1;
}

int CellTreeStats::finest_boundary_level() const {
  for (size_t l = boundary_leaves_per_level.size(); l-- > 0;)
    if (boundary_leaves_per_level[l]) return static_cast<int>(l);
  return -1;
}

int32_t CellTree::locate(uint32_t block, LatticeIndex p) const {
  int32_t index = static_cast<int32_t>(block);
  while (!cells_[index].is_leaf()) {
    const Cell& c = cells_[index];
    const uint32_t half = size_of(c) / 2;
    const int octant = (p.i >= c.origin.i + half ? 1 : 0) | (p.j >= c.origin.j + half ? 2 : 0) |
                       (p.k >= c.origin.k + half ? 4 : 0);
    index = c.first_child + octant;
  }
  return index;
}

void CellTree::leaves_containing(uint32_t block, LatticeIndex p, std::vector<int32_t>& out) const {
  out.clear();
  std::vector<int32_t> stack{static_cast<int32_t>(block)};
  while (!stack.empty()) {
    const int32_t index = stack.back();
    stack.pop_back();
    const Cell& c = cells_[index];
    if (c.is_leaf()) {
      out.push_back(index);
      continue;
    }
    const uint32_t half = size_of(c) / 2;
    const uint32_t mid[3] = {c.origin.i + half, c.origin.j + half, c.origin.k + half}, q[3] = {p.i, p.j, p.k};
    for (int octant = 0; octant < 8; ++octant) {
      bool holds = true;  // the closed child box holds p
      for (int a = 0; a < 3; ++a) holds &= ((octant >> a) & 1) ? q[a] >= mid[a] : q[a] <= mid[a];
      if (holds) stack.push_back(c.first_child + octant);
    }
  }
}

// Across blocks the rule is checked at the leaf's corners on a shared block boundary: a leaf of another block
// touching this one meets it in a face, edge or corner of the finer of the two (the blocks share that entity and
// split it alike), which holds a corner of it.
void CellTree::balance_across_blocks(const Cell& c) {
  std::vector<BlockPoint> views;
  std::vector<int32_t> around;
  for (int k = 0; k < 8; ++k) {
    const LatticeIndex p = corner(c, k);
    if (!lattice_.on_shared_boundary(c.block, p)) continue;
    lattice_.representations(c.block, p, views);
    for (size_t v = 1; v < views.size(); ++v)
      for (bool split_one = true; split_one;) {
        split_one = false;
        leaves_containing(views[v].block, views[v].p, around);
        for (int32_t leaf : around)
          if (cells_[leaf].level + 1 < c.level) {
            split(leaf);
            ++stats_.balance_splits;
            split_one = true;
            break;  // the leaves around changed
          }
      }
  }
}

bool CellTree::has_finer_face_or_edge_neighbour(int32_t leaf) const {
  const Cell& c = cells_[leaf];
  const int64_t s = size_of(c), n = lattice_.n();
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int away = std::abs(dx) + std::abs(dy) + std::abs(dz);
        if (away == 0 || away == 3) continue;
        // The centre of the neighbour region of the same size: a finer leaf holds it iff the region is split.
        const int64_t q[3] = {c.origin.i + dx * s + s / 2, c.origin.j + dy * s + s / 2, c.origin.k + dz * s + s / 2};
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) continue;
        if (cells_[locate(c.block, {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})].level > c.level) return true;
      }
  return false;
}

// The neighbour leaf of a leaf at `level` must be split: coarser than level-1 (2:1), or a boundary leaf coarser
// than `level` across a face or an edge (the cut-cell rule, cell_tree.h).
bool CellTree::must_split(const Cell& neighbour, int level, bool shares_face_or_edge) const {
  if (neighbour.level + 1 < level) return true;
  return shares_face_or_edge && neighbour.boundary && neighbour.level < level;
}

// 2:1 rule: a leaf at level l must not touch (by face, edge or corner) a leaf coarser than l-1; and the cut-cell
// rule. Processing leaves from the finest level down lets each split ripple outwards once: a split makes
// children of the level being processed at the latest, which this pass still visits.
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
            const bool face_or_edge = std::abs(dx) + std::abs(dy) + std::abs(dz) < 3;
            // A lattice point strictly inside the neighbour region of the same size.
            const int64_t pi = c.origin.i + dx * s + s / 2, pj = c.origin.j + dy * s + s / 2,
                          pk = c.origin.k + dz * s + s / 2;
            if (pi < 0 || pj < 0 || pk < 0 || pi >= n || pj >= n || pk >= n) continue;  // another block, or none
            const LatticeIndex p{uint32_t(pi), uint32_t(pj), uint32_t(pk)};
            for (int32_t leaf = locate(c.block, p); must_split(cells_[leaf], level, face_or_edge);
                 leaf = locate(c.block, p)) {
              ++(cells_[leaf].level + 1 < level ? stats_.balance_splits : stats_.boundary_deepened);
              split(leaf);
            }
          }
      if (lattice_.multi_block()) balance_across_blocks(c);
    }
  }
}

void CellTree::split_leaves(const std::vector<int32_t>& leaves) {
  for (int32_t leaf : leaves)
    if (cells_[leaf].is_leaf() && cells_[leaf].level < leaf_level()) split(leaf);
  balance();
  collect_leaves();
}

void CellTree::collect_leaves() {
  leaves_.clear();
  const CellTreeStats before = stats_;
  stats_ = CellTreeStats{};
  stats_.balance_splits = before.balance_splits;
  stats_.boundary_deepened = before.boundary_deepened;
  stats_.leaves_per_level.assign(lattice_.levels(), 0);
  stats_.boundary_leaves_per_level.assign(lattice_.levels(), 0);
  std::vector<int32_t> stack;
  for (uint32_t b = lattice_.blocks(); b-- > 0;) stack.push_back(static_cast<int32_t>(b));
  while (!stack.empty()) {
    const int32_t index = stack.back();
    stack.pop_back();
    const Cell& c = cells_[index];
    if (c.is_leaf()) {
      leaves_.push_back(index);
      ++stats_.leaves_per_level[c.level];
      if (c.boundary) ++stats_.boundary_leaves, ++stats_.boundary_leaves_per_level[c.level];
    } else {
      for (int octant = 7; octant >= 0; --octant) stack.push_back(c.first_child + octant);
    }
  }
  stats_.cells = static_cast<int64_t>(cells_.size());
  stats_.leaves = static_cast<int64_t>(leaves_.size());
}

}  // namespace hexref
