#include "subdivide/corner_snapping.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace hexref {

CornerRegions::CornerRegions(const CellTree& tree, const CornerField& corners, double snap_band)
    : tree_(tree), lattice_(tree.lattice()), corners_(corners), band_(snap_band) {}

bool CornerRegions::snap(const BlockPoint& bp, int inner, int outer, SnapRule rule) {
  const LatticeIndex p = bp.p;
  const uint64_t key = lattice_.key(bp.block, p);
  if (snapped_.find(key) != nullptr) return false;  // once per corner
  const double distance = corners_.at(key).distance;  // NaN where not measured: never snapped
  const int coarsest = tree_.stats().coarsest_boundary_level();
  if (!(distance <= std::ldexp(band_, tree_.leaf_level() - std::max(coarsest, 0)))) return false;  // the widest band
  int level = -1;
  if (lattice_.on_shared_boundary(bp.block, p)) {
    if (rule != SnapRule::Any) return false;
    std::vector<BlockPoint> views;
    lattice_.representations(bp.block, p, views);
    for (const BlockPoint& v : views) {
      const int l = level_around(v, inner, outer);
      if (l < 0 || (level >= 0 && l != level)) return false;
      level = l;
    }
  } else {
    level = level_around(bp, inner, outer);
  }
  if (level < 0) return false;
  if (!(distance <= std::ldexp(band_, tree_.leaf_level() - level))) return false;
  const int now = region(key);
  if (now != inner && now != outer) return false;
  if (rule == SnapRule::Simple && !simple_point(neighbourhood(bp, now, level))) return false;
  if (rule == SnapRule::JoinsOnce && !joins_once(neighbourhood(bp, now == inner ? outer : inner, level))) return false;
  snapped_[key] = now == inner ? outer : inner;
  ++snaps_;
  return true;
}

void CornerRegions::forget_snaps() {
  decltype(snapped_) empty{~uint64_t(0)};
  std::swap(snapped_, empty);
  snaps_ = 0;
}

// The cells of bp's block around the corner (those outside the block are another view's).
int CornerRegions::level_around(const BlockPoint& bp, int inner, int outer) const {
  const LatticeIndex p = bp.p;
  const uint32_t n = lattice_.n();
  int level = -1;
  for (int o = 0; o < 8; ++o) {
    const int64_t qi = int64_t(p.i) - ((o & 1) ? 0 : 1), qj = int64_t(p.j) - ((o & 2) ? 0 : 1),
                  qk = int64_t(p.k) - ((o & 4) ? 0 : 1);
    if (qi < 0 || qj < 0 || qk < 0 || qi >= n || qj >= n || qk >= n) continue;
    const int32_t leaf = tree_.locate(bp.block, {uint32_t(qi), uint32_t(qj), uint32_t(qk)});
    const Cell& c = tree_.cells()[leaf];
    if (level >= 0 && c.level != level) return -1;
    level = c.level;
    for (int k = 0; k < 8; ++k) {
      const int r = region(tree_.corner_key(c, k));
      if (r != inner && r != outer) return -1;
    }
    if (level < tree_.leaf_level() && tree_.has_finer_face_or_edge_neighbour(leaf)) return -1;
  }
  return level >= tree_.stats().coarsest_boundary_level() ? level : -1;
}

Neighbourhood CornerRegions::neighbourhood(const BlockPoint& bp, int region_id, int level) const {
  const LatticeIndex p = bp.p;
  const int64_t s = int64_t(1) << (lattice_.levels() - level);
  Neighbourhood in{};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int64_t q[3] = {p.i + dx * s, p.j + dy * s, p.k + dz * s};
        const int id = (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] > lattice_.n() || q[1] > lattice_.n() || q[2] > lattice_.n())
          continue;  // outside the domain: the exterior side
        in[id] = region(lattice_.key(bp.block, {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})) == region_id;
      }
  return in;
}

}  // namespace hexref
