// Paper steps S29, S32, S33, S40: the hierarchical cell tree of recursive tri-linear splitting, started from
// the scaffold: one root per block (the domain cuboid, S22, or the hexes of a hex scaffold, S20-S21; lattice.h).
// A cell at tree level l spans 2^(levels-l) lattice units per axis of its block.
//
// Splitting stops one level above the element level: the last split is the final midpoint split of
// mesh_builder, whose topology comes from the boundary-cell case table (S37).
// Adaptive mode splits only boundary cells (S29: the closed cell meets a triangle, decided exactly), each down to
// its boundary depth (the deepest tree level by default; shallower where the run refines locally, issue 20), and
// then restores the 2:1 rule across faces, edges and corners (beyond the paper: it keeps every hanging node a
// plain edge midpoint or face centre), across block boundaries too (through the blocks' shared entities).
// With boundary cells at several depths one more rule holds: no boundary leaf has a finer leaf across a face or an
// edge (the cut-cell construction cuts a face alike from both sides only between cells of one level, and a
// transition template fills only a cell the surface does not cross); a boundary leaf that has one is split, which
// ripples along the surface until the whole connected band of boundary cells has one depth.
// Uniform mode splits every cell.
// Arithmetic: decisions by the exact triangle-box test of the surface index; lattice integers otherwise.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "subdivide/lattice.h"

namespace hexref {

enum class SplitMode { Adaptive, Uniform };

struct Cell {
  LatticeIndex origin;       // lattice coordinates of corner 0 in its block
  uint32_t block = 0;        // the scaffold block (root) it lies in
  int32_t first_child = -1;  // children are first_child .. first_child+7, octant order (x fastest)
  uint8_t level = 0;
  bool boundary = false;     // S29: the closed cell meets the surface (set on the cells the split visited)
  bool is_leaf() const { return first_child < 0; }
};

struct CellTreeStats {
  int64_t cells = 0, leaves = 0, boundary_leaves = 0, balance_splits = 0;
  int64_t boundary_deepened = 0;  // boundary leaves split because a finer leaf touched them by a face or an edge
  std::vector<int64_t> leaves_per_level, boundary_leaves_per_level;
  int coarsest_boundary_level() const;  // -1: no boundary leaf
  int finest_boundary_level() const;
};

class CellTree {
 public:
  // meets_surface(block, lo, hi) decides S29 for the closed cell of lattice points lo..hi of `block`.
  using BoxPredicate = std::function<bool(uint32_t block, LatticeIndex lo, LatticeIndex hi)>;
  // boundary_depth(block, lo, hi): the tree level the boundary cells inside that closed cell are split down to
  // (at most leaf_level(), not increasing under splitting). Empty: leaf_level() everywhere.
  using DepthFunction = std::function<int(uint32_t block, LatticeIndex lo, LatticeIndex hi)>;

  // The tree keeps meets_surface: later splits (split_leaves, the ripple) decide their children's boundary flag.
  CellTree(const Lattice& lattice, SplitMode mode, BoxPredicate meets_surface, DepthFunction boundary_depth = {});

  const Lattice& lattice() const { return lattice_; }
  int leaf_level() const { return lattice_.levels() - 1; }  // deepest tree level
  const std::vector<Cell>& cells() const { return cells_; }
  const std::vector<int32_t>& leaves() const { return leaves_; }  // deterministic: block order, depth-first, octant order
  uint32_t size_of(const Cell& c) const { return 1u << (lattice_.levels() - c.level); }
  LatticeIndex corner(const Cell& c, int vtk_corner) const;
  uint64_t corner_key(const Cell& c, int vtk_corner) const { return lattice_.key(c.block, corner(c, vtk_corner)); }
  Vec3 corner_point(const Cell& c, int vtk_corner) const { return lattice_.point(c.block, corner(c, vtk_corner)); }
  // The leaf of `block` containing lattice point p (points on shared faces go to the cell with the larger origin).
  int32_t locate(uint32_t block, LatticeIndex p) const;
  int32_t locate(LatticeIndex p) const { return locate(0, p); }
  // Every leaf of `block` whose closed cell holds p.
  void leaves_containing(uint32_t block, LatticeIndex p, std::vector<int32_t>& out) const;
  const CellTreeStats& stats() const { return stats_; }
  // A leaf finer than this one shares a face or an edge with it (within its block).
  bool has_finer_face_or_edge_neighbour(int32_t leaf) const;
  // Splits these leaves (the transition placement refines a leaf no template realises, src/transition/), then
  // restores the 2:1 rule and the leaf list.
  void split_leaves(const std::vector<int32_t>& leaves);

 private:
  void split(int32_t cell);  // children of a boundary cell get their boundary flag from meets_surface_
  int boundary_depth(const Cell& c) const;
  bool must_split(const Cell& neighbour, int level, bool shares_face_or_edge) const;
  void refine(SplitMode mode);
  void balance();
  void balance_across_blocks(const Cell& c);
  void collect_leaves();

  Lattice lattice_;
  BoxPredicate meets_surface_;
  DepthFunction boundary_depth_;
  std::vector<Cell> cells_;
  std::vector<int32_t> leaves_;
  CellTreeStats stats_;
};

}  // namespace hexref
