#include "subdivide/local_refinement.h"

#include <algorithm>

namespace hexref {

int RefinementRequests::deepest() const {
  int d = everywhere;
  for (int e : object) d = std::max(d, e);
  for (const Spot& s : spots) d = std::max(d, s.extra);
  return d;
}

int RefinementRequests::object_extra(int k) const {
  return std::max(everywhere, k < static_cast<int>(object.size()) ? object[k] : 0);
}

void RefinementRequests::normalise() {
  if (object.empty()) return;
  everywhere = std::max(everywhere, *std::min_element(object.begin(), object.end()));
  for (int& e : object) e = std::max(e, everywhere);
  spots.erase(std::remove_if(spots.begin(), spots.end(), [&](const Spot& s) { return s.extra <= everywhere; }),
              spots.end());
}

namespace {
bool closed_boxes_meet(const Box3& a, const Box3& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}
}  // namespace

CellTree::DepthFunction boundary_depth_function(const RefinementRequests& requests, const SurfaceIndex& surfaces,
                                                const Lattice& lattice, int levels) {
  const bool by_object = std::any_of(requests.object.begin(), requests.object.end(),
                                     [&](int e) { return e > requests.everywhere; });
  return [&requests, &surfaces, &lattice, levels, by_object](uint32_t block, LatticeIndex lo, LatticeIndex hi) {
    const Box3 box = lattice.cell_bounds(block, lo, hi);
    int extra = requests.everywhere;
    for (const RefinementRequests::Spot& s : requests.spots)
      if (s.extra > extra && closed_boxes_meet(s.box, box)) extra = s.extra;
    if (by_object) {
      thread_local std::vector<int> met;
      surfaces.objects_meeting_box(box, met);
      for (int k : met) extra = std::max(extra, requests.object_extra(k));
    }
    return levels - 1 + extra;  // a leaf at tree level l makes elements of level l + 1
  };
}

}  // namespace hexref
