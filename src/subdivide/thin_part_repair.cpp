#include "subdivide/thin_part_repair.h"

#include <utility>

namespace hexref {

ThinPartRepair::ThinPartRepair(const std::vector<ThinEdge>* edges, const SurfaceIndex& surfaces,
                               const CornerField& corners, CornerRegions& regions)
    : edges_(edges), surfaces_(surfaces), corners_(corners), regions_(regions) {}

int64_t ThinPartRepair::snap() {
  if (!edges_) return 0;
  const int64_t before = regions_.snaps();
  const Lattice& lattice = regions_.lattice();
  for (bool changed = true; changed;) {
    changed = false;
    for (const ThinEdge& e : *edges_) {
      if (regions_.region(e.a) != regions_.region(e.b)) continue;  // a corner is in the part already
      const int inner = e.object + 1, outer = surfaces_.parent_region(inner);
      auto snap_one = [&](const BlockPoint& p) {
        const uint64_t key = lattice.key(p.block, p.p);
        if (forbidden_.find(key)) return false;
        if (!regions_.snap(p, inner, outer, SnapRule::JoinsOnce)) return false;
        snapped_.try_emplace(key, 1);
        return true;
      };
      const bool a_first = corners_.at(lattice.key(e.a.block, e.a.p)).distance <=
                           corners_.at(lattice.key(e.b.block, e.b.p)).distance;
      changed |= snap_one(a_first ? e.a : e.b) || snap_one(a_first ? e.b : e.a);
    }
  }
  return regions_.snaps() - before;
}

bool ThinPartRepair::retry(int attempt, const std::vector<uint64_t>& kept_bridge_corners) {
  if (!edges_ || attempt + 1 >= kAttempts) return false;
  bool forbidden = false;
  for (uint64_t k : kept_bridge_corners)
    if (snapped_.find(k) && forbidden_.try_emplace(k, 1).second) forbidden = true;
  if (!forbidden) return false;
  regions_.forget_snaps();
  decltype(snapped_) empty{~uint64_t(0)};
  std::swap(snapped_, empty);
  return true;
}

}  // namespace hexref
