// Corner snapping (paper S38: BOUNDARY vertices may carry either sign): the regions of the leaf corners as the final
// split reads them, the exact region of each corner (CornerField) unless a snap moved it across the surface.
// A corner is snapped to remove a bridge the face decisions cannot (face_decisions.h) or to make a thin part
// appear (thin_part_repair.h). A snap is allowed only
//  - between the two regions of one surface, the corner in one of them, and the cells of its block around it
//    leaves of one level (no coarser than the coarsest boundary leaf), none with a finer leaf across a face or an
//    edge, whose corners all lie in those two
//    regions (so no cell that a transition template may fill becomes a cut cell, and every cut cell stays a
//    two-region cell of that surface);
//  - within the snap band of that level (the corner's distance to the surface <= band), once per corner;
//  - and by its rule: Any; Simple (the corner is a simple point, digital_topology.h: the topology of both sides is
//    kept); JoinsOnce (it extends one part of its new side). On a hex scaffold a corner on a boundary shared by
//    blocks has cells in several blocks: they are checked through every block's view of it, and only the Any rule
//    applies there (Simple and JoinsOnce read one block's 3x3x3 lattice box).
//
// Arithmetic: the distance is the classification's floating-point |d| (it only chooses corners); regions are exact.
#pragma once
#include <cstdint>

#include "core/flat_map.h"
#include "subdivide/cell_tree.h"
#include "subdivide/digital_topology.h"
#include "subdivide/vertex_classification.h"

namespace hexref {

enum class SnapRule { Any, Simple, JoinsOnce };

class CornerRegions {
 public:
  // snap_band: the band at the tree's deepest level (it doubles per level above).
  CornerRegions(const CellTree& tree, const CornerField& corners, double snap_band);

  // The region of the leaf corner of lattice key `key` (or of a block's view of it), snaps included.
  int region(uint64_t key) const {
    if (snapped_.size() == 0) return corners_.at(key).region;
    const int32_t* s = snapped_.find(key);
    return s ? *s : corners_.at(key).region;
  }
  int region(const BlockPoint& p) const { return region(lattice_.key(p.block, p.p)); }

  // Moves corner p from `inner` to `outer` or back, if the rules above allow it; true if it did.
  bool snap(const BlockPoint& p, int inner, int outer, SnapRule rule);
  int64_t snaps() const { return snaps_; }  // since construction or the last forget_snaps
  void forget_snaps();
  const Lattice& lattice() const { return lattice_; }

  // Which of the 27 lattice points around p (one cell of tree level `level` apart) lie in `region` (outside the
  // domain: none).
  Neighbourhood neighbourhood(const BlockPoint& p, int region, int level) const;

 private:
  // The level of the cells around p when the rules above allow a snap there, else -1.
  int level_around(const BlockPoint& p, int inner, int outer) const;

  const CellTree& tree_;
  const Lattice& lattice_;
  const CornerField& corners_;
  double band_;
  FlatMap<uint64_t, int32_t, Hash64> snapped_{~uint64_t(0)};  // lattice key -> region after snapping
  int64_t snaps_ = 0;
};

}  // namespace hexref
