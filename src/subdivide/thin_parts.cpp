#include "subdivide/thin_parts.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/cancel.h"
#include "core/hex_mesh.h"
#include "core/parallel.h"

namespace hexref {

namespace {

// Region r lies inside object k (region k + 1) or is that object.
bool inside_object(const SurfaceIndex& surfaces, int region, int object) {
  for (int r = region; r > 0; r = surfaces.parent_region(r))
    if (r == object + 1) return true;
  return false;
}

// Crossing parameters closer than this (relative to the edge) are one crossing: a segment through a mesh edge
// or vertex hits every triangle there.
constexpr double kSameCrossing = 1e-9;

// The narrowest part of the other side along a same-region edge, if the surface of `object` crosses it.
bool thin_part(const SurfaceIndex& surfaces, int object, const Vec3& pa, const Vec3& pb, double& t0, double& t1) {
  const std::vector<double> raw = surfaces.crossings(object, pa, pb);
  std::vector<double> t;
  for (double s : raw)
    if (t.empty() || s - t.back() > kSameCrossing) t.push_back(s);
  // Both ends are in one region (exact), so a real crossing count is even; an odd count is a touching or a
  // rounding artefact, which says nothing reliable about a part.
  if (t.size() < 2 || t.size() % 2 != 0) return false;
  t0 = t[0];
  t1 = t[1];
  for (size_t i = 2; i + 1 < t.size(); i += 2)
    if (t[i + 1] - t[i] < t1 - t0) { t0 = t[i]; t1 = t[i + 1]; }
  return true;
}

}  // namespace

std::vector<ThinEdge> find_thin_edges(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners) {
  std::vector<std::pair<uint64_t, uint64_t>> keys;
  for (int32_t leaf : tree.leaves()) {
    const Cell& cell = tree.cells()[leaf];
    if (!cell.boundary) continue;
    for (const auto& e : kHexEdges) {
      uint64_t a = tree.corner_key(cell, e[0]), b = tree.corner_key(cell, e[1]);
      if (a > b) std::swap(a, b);
      keys.push_back({a, b});
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  auto view = [&](uint64_t k) { return corners.points[*corners.index.find(k)]; };
  const Lattice& lattice = tree.lattice();
  std::vector<ThinEdge> found(keys.size());
  std::vector<uint8_t> thin(keys.size(), 0);
  parallel_for(IndexRange(0, keys.size(), 512), [&](const IndexRange& r) {
    check_cancelled();
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const BlockPoint a = view(keys[i].first), b = view(keys[i].second);
      const int region = corners.at(keys[i].first).region;
      if (corners.at(keys[i].second).region != region) continue;
      const Vec3 pa = lattice.point(a.block, a.p), pb = lattice.point(b.block, b.p);
      // The narrowest part over all objects crossing the edge.
      for (int k = 0; k < surfaces.objects(); ++k) {
        double t0 = 0, t1 = 0;
        if (!thin_part(surfaces, k, pa, pb, t0, t1)) continue;
        const double width = (t1 - t0) * std::sqrt(dot(pb - pa, pb - pa));
        if (thin[i] && width >= found[i].width) continue;
        thin[i] = 1;
        found[i] = {a, b, k, !inside_object(surfaces, region, k), width, pa + (0.5 * (t0 + t1)) * (pb - pa)};
      }
    }
  });
  std::vector<ThinEdge> out;
  for (size_t i = 0; i < keys.size(); ++i)
    if (thin[i]) out.push_back(found[i]);
  return out;
}

ThinParts summarize_thin_parts(const std::vector<ThinEdge>& edges, const Lattice& lattice, int leaf_level,
                               int max_spots) {
  ThinParts parts;
  parts.edges = static_cast<int64_t>(edges.size());
  for (const ThinEdge& e : edges) parts.wall_edges += e.wall;
  const Vec3 cell = (double(1u << (lattice.levels() - leaf_level)) / lattice.n()) * lattice.block_extent();
  parts.leaf_edge = std::max(cell.x, std::max(cell.y, cell.z));
  std::vector<size_t> order(edges.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return edges[a].width < edges[b].width; });
  const double radius = ThinParts::kSpotRadius * parts.leaf_edge;
  auto near = [&](const Vec3& p, const Vec3& q) { return dot(p - q, p - q) <= radius * radius; };
  for (size_t i : order) {
    if (static_cast<int>(parts.spots.size()) >= max_spots) break;
    const ThinEdge& e = edges[i];
    if (std::any_of(parts.spots.begin(), parts.spots.end(), [&](const ThinSpot& s) { return near(s.at, e.at); })) continue;
    ThinSpot s{e.object, e.wall, e.at, e.width, 0};
    for (const ThinEdge& f : edges) s.edges += near(s.at, f.at);
    parts.spots.push_back(s);
  }
  return parts;
}

}  // namespace hexref
