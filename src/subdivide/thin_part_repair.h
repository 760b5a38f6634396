// Thin-part repair (spec/subdivision.md "Thin parts"): the corners of a thin edge (thin_parts.h) lie in one region
// and the surface crosses the edge into a part narrower than the cell and back (a wall of the object or a gap
// outside it). Snapping one corner within the band into that part (corner_snapping.h, rule JoinsOnce) makes the
// part appear, one cell thick, instead of a hole (or a bridge) in the interface. The nearer corner is tried first;
// corners whose neighbours are not yet in the part become eligible when the part grows towards them, so the snaps
// repeat until nothing changes. A snap that ends on a face whose bridge is kept (face_decisions.h) is withdrawn:
// the snaps start again without it, a few times at most.
#pragma once
#include <cstdint>
#include <vector>

#include "core/flat_map.h"
#include "octree/surface_index.h"
#include "subdivide/corner_snapping.h"
#include "subdivide/thin_parts.h"

namespace hexref {

class ThinPartRepair {
 public:
  // edges: the thin edges to repair (null: none, every call does nothing).
  ThinPartRepair(const std::vector<ThinEdge>* edges, const SurfaceIndex& surfaces, const CornerField& corners,
                 CornerRegions& regions);

  // Snaps corners into the thin parts until nothing changes; returns how many.
  int64_t snap();
  // Before attempt + 1: forbids the snapped corners among `kept_bridge_corners` and, if any was new, forgets every
  // snap (also the bridge snaps of `regions`) and returns true to ask for that attempt.
  bool retry(int attempt, const std::vector<uint64_t>& kept_bridge_corners);
  static constexpr int kAttempts = 4;

 private:
  const std::vector<ThinEdge>* edges_;
  const SurfaceIndex& surfaces_;
  const CornerField& corners_;
  CornerRegions& regions_;
  FlatMap<uint64_t, uint8_t, Hash64> snapped_{~uint64_t(0)};    // corners this repair snapped
  FlatMap<uint64_t, uint8_t, Hash64> forbidden_{~uint64_t(0)};  // corners it may not snap
};

}  // namespace hexref
