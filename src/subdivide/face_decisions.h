// Face decisions of the cut cells (paper S38, spec/subdivision.md "Bridges"): an ambiguous leaf face (its inside
// corners diagonal) is cut one way or the other, and both cells sharing it must cut it the same way. The decisions
// are global, one per face: the asymptotic decider's choice (boundary_cell.h), flipped on a face whose choice makes
// a bridge piece in one of its cells unless the flip makes a bridge in another; where every choice makes a bridge,
// a corner of the face is snapped across the surface (corner_snapping.h: a simple one first, then any) and the
// faces are decided again, for a bounded number of rounds. The bridges then kept are counted and their faces'
// corners listed (the thin-part repair withdraws its snaps there).
//
// Arithmetic: the decider is exact on the classification's distances; the rest is combinatorial.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/flat_map.h"
#include "octree/surface_index.h"
#include "subdivide/cell_tree.h"
#include "subdivide/corner_snapping.h"

namespace hexref {

// Thrown when a leaf's corners lie in regions that no single surface separates: two surfaces pass through one
// cell closer than the resolution (S38: such cells need further splitting).
class SurfacesTooClose : public Error {
 public:
  SurfacesTooClose(const std::string& what, const Box3& cell, int level)
      : Error(ErrorKind::InvariantViolated, what), cell(cell), level(level) {}
  Box3 cell;  // the leaf's closed box and tree level (where the run refines, local_refinement.h)
  int level = 0;
};

// The two regions present at a cut leaf's corners: the object whose surface separates them (0-based), its inside
// region and the region just outside it. Throws SurfacesTooClose (naming the cell) when no single surface does.
struct CutSides {
  int object = 0, inner = 0, outer = 0;
};
CutSides separating_sides(const SurfaceIndex& surfaces, const std::array<int, 8>& region, const CellTree& tree,
                          const Cell& cell);

// A leaf face keyed by its smallest corner key and the key of the corner opposite it: the same from both cells,
// also across blocks (two distinct leaf faces never share a diagonal). `key`: the cell's 8 corner keys, VTK order.
std::pair<uint64_t, uint64_t> leaf_face_key(const std::array<uint64_t, 8>& key, int face);

class FaceDecisions {
 public:
  FaceDecisions(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners, CornerRegions& regions);

  // Decides every ambiguous face of the cut leaves (the leaves whose corners, snaps included, lie in two regions).
  void decide();
  // Per face of a cut leaf (corner keys in VTK order): 1 joins its inside corners, 0 separates them, -1 undecided
  // (not ambiguous).
  std::array<int8_t, 6> joined(const std::array<uint64_t, 8>& corner_keys) const;

  int64_t bridge_flips() const { return bridge_flips_; }  // of the last round
  int64_t bridges_kept() const { return bridges_kept_; }
  const std::vector<uint64_t>& kept_bridge_corners() const { return kept_bridge_corners_; }
  void release();  // gives the decisions' memory back

 private:
  using Key2 = std::pair<uint64_t, uint64_t>;
  struct CutCell {
    int inner = 0, outer = 0;
    uint32_t block = 0;
    std::array<LatticeIndex, 8> corner;
    std::array<uint64_t, 8> key;
    std::array<bool, 8> inside;
    std::array<double, 8> value;
  };
  struct FaceUsers;  // the (cell, face) pairs of each face key
  bool read_cut_cell(const Cell& cell, CutCell& out) const;
  bool decide_once(bool snap);
  std::array<int8_t, 6> decisions_of(const CutCell& c) const { return joined(c.key); }
  void flip_bridges(const std::vector<CutCell>& cells, const FaceUsers& users);
  bool snap_kept_bridges(const std::vector<CutCell>& cells, bool snap);

  const CellTree& tree_;
  const SurfaceIndex& surfaces_;
  const CornerField& corners_;
  CornerRegions& regions_;
  FlatMap<Key2, int8_t, HashPair64> decision_{{~uint64_t(0), ~uint64_t(0)}};
  int64_t bridge_flips_ = 0, bridges_kept_ = 0;
  std::vector<uint64_t> kept_bridge_corners_;  // corners of the faces of the last kept bridges
};

}  // namespace hexref
