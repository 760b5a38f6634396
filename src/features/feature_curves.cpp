#include "features/feature_curves.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "exact/point_triangle_distance.h"
#include "input/edge_table.h"

namespace hexref {

namespace {

Vec3 unit_normal(const SurfaceMesh& s, uint32_t t) {
  const Tri& tri = s.triangles[t];
  const Vec3 c = cross(s.vertices[tri[1]] - s.vertices[tri[0]], s.vertices[tri[2]] - s.vertices[tri[0]]);
  const double l = norm(c);
  return l > 0 ? (1.0 / l) * c : Vec3{};
}

bool segment_less(const FeatureSegment& s, const FeatureSegment& t) {
  if (!(s.a == t.a)) return lex_less(s.a, t.a);
  return lex_less(s.b, t.b);
}

}  // namespace


FeatureCurves::FeatureCurves(const SurfaceMesh& surface, double cos_sharp, double radius) : radius_(radius) {
  const EdgeTable edges = build_edge_table(surface);
  std::vector<int> sharp_degree(surface.vertices.size(), 0);
  for (size_t g = 0; g < edges.edge_count(); ++g) {
    if (edges.uses_of(g) != 2) continue;  // validated input: every edge has two triangles
    const EdgeUse& u = edges.use(g, 0);
    const Vec3 n1 = unit_normal(surface, u.triangle), n2 = unit_normal(surface, edges.use(g, 1).triangle);
    // Consistently oriented neighbours: their normals' dot is the cosine of the dihedral's supplement.
    if (!(dot(n1, n2) < cos_sharp)) continue;
    Vec3 a = surface.vertices[u.lo], b = surface.vertices[u.hi];
    if (lex_less(b, a)) std::swap(a, b);
    segments_.push_back({a, b});
    ++sharp_degree[u.lo];
    ++sharp_degree[u.hi];
  }
  std::sort(segments_.begin(), segments_.end(), segment_less);  // independent of vertex and triangle numbering
  build_chains(surface, edges, cos_sharp, sharp_degree);
  for (size_t v = 0; v < surface.vertices.size(); ++v)
    if (sharp_degree[v] > 0 && sharp_degree[v] != 2) corners_.push_back(surface.vertices[v]);
  std::sort(corners_.begin(), corners_.end(), lex_less);
  if (!(radius_ > 0)) return;
  for (uint32_t i = 0; i < segments_.size(); ++i) {
    // Every cell the segment's bounding box meets (cells have the radius as side, so a query visits 27).
    const auto lo = cell_of(Vec3{std::min(segments_[i].a.x, segments_[i].b.x), std::min(segments_[i].a.y, segments_[i].b.y),
                                 std::min(segments_[i].a.z, segments_[i].b.z)});
    const auto hi = cell_of(Vec3{std::max(segments_[i].a.x, segments_[i].b.x), std::max(segments_[i].a.y, segments_[i].b.y),
                                 std::max(segments_[i].a.z, segments_[i].b.z)});
    if ((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) > 4096) continue;  // far longer than the radius
    for (int64_t x = lo[0]; x <= hi[0]; ++x)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t z = lo[2]; z <= hi[2]; ++z) segment_cells_[cell_key(x, y, z)].push_back(i);
  }
  for (uint32_t i = 0; i < corners_.size(); ++i) {
    const auto c = cell_of(corners_[i]);
    corner_cells_[cell_key(c[0], c[1], c[2])].push_back(i);
  }
}

// Walks the sharp edges from each corner to the next corner; what is left are closed creases.
void FeatureCurves::build_chains(const SurfaceMesh& surface, const EdgeTable& edges, double cos_sharp,
                                 const std::vector<int>& sharp_degree) {
  std::vector<std::vector<uint32_t>> next(surface.vertices.size());
  for (size_t g = 0; g < edges.edge_count(); ++g) {
    if (edges.uses_of(g) != 2) continue;
    const EdgeUse& u = edges.use(g, 0);
    if (!(dot(unit_normal(surface, u.triangle), unit_normal(surface, edges.use(g, 1).triangle)) < cos_sharp)) continue;
    next[u.lo].push_back(u.hi);
    next[u.hi].push_back(u.lo);
  }
  std::set<std::pair<uint32_t, uint32_t>> used;
  auto walk = [&](uint32_t from, uint32_t to) {
    std::vector<Vec3> chain{surface.vertices[from]};
    uint32_t prev = from, cur = to;
    used.insert({std::min(from, to), std::max(from, to)});
    for (;;) {
      chain.push_back(surface.vertices[cur]);
      if (sharp_degree[cur] != 2 || cur == from) break;
      const uint32_t n = next[cur][0] == prev ? next[cur][1] : next[cur][0];
      if (used.count({std::min(cur, n), std::max(cur, n)})) break;
      used.insert({std::min(cur, n), std::max(cur, n)});
      prev = cur;
      cur = n;
    }
    if (lex_less(chain.back(), chain.front())) std::reverse(chain.begin(), chain.end());
    chains_.push_back(std::move(chain));
  };
  // Start at vertices in position order, so the chains do not depend on vertex numbering.
  std::vector<uint32_t> order;
  for (uint32_t v = 0; v < surface.vertices.size(); ++v)
    if (sharp_degree[v] > 0) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return lex_less(surface.vertices[a], surface.vertices[b]); });
  for (uint32_t v : order)
    if (sharp_degree[v] != 2)
      for (uint32_t n : next[v])
        if (!used.count({std::min(v, n), std::max(v, n)})) walk(v, n);
  for (uint32_t v : order)
    for (uint32_t n : next[v])
      if (!used.count({std::min(v, n), std::max(v, n)})) walk(v, n);
  std::sort(chains_.begin(), chains_.end(), [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), lex_less);
  });
}

std::array<int64_t, 3> FeatureCurves::cell_of(const Vec3& p) const {
  return {static_cast<int64_t>(std::floor(p.x / radius_)), static_cast<int64_t>(std::floor(p.y / radius_)),
          static_cast<int64_t>(std::floor(p.z / radius_))};
}

int64_t FeatureCurves::cell_key(int64_t i, int64_t j, int64_t k) const {
  constexpr int64_t kSpan = int64_t(1) << 20;  // cells per axis before keys wrap (a wrap only adds candidates)
  auto w = [&](int64_t x) { return ((x % kSpan) + kSpan) % kSpan; };
  return (w(i) << 40) | (w(j) << 20) | w(k);
}

// The index of the nearest item within the radius (ties: the lower index) among those filed in the 27 cells
// around p; distance2(i) is the squared distance from p to item i.
template <class Distance2>
uint32_t FeatureCurves::nearest_filed(const std::unordered_map<int64_t, std::vector<uint32_t>>& cells, const Vec3& p,
                                      Distance2 distance2) const {
  const auto c = cell_of(p);
  double best = radius_ * radius_;
  uint32_t best_index = UINT32_MAX;
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dz = -1; dz <= 1; ++dz) {
        const auto it = cells.find(cell_key(c[0] + dx, c[1] + dy, c[2] + dz));
        if (it == cells.end()) continue;
        for (uint32_t i : it->second) {
          const double d = distance2(i);
          if (d < best || (d == best && i < best_index)) best = d, best_index = i;
        }
      }
  return best_index;
}

bool FeatureCurves::nearest_point(const Vec3& p, Vec3& out) const {
  if (!(radius_ > 0)) return false;
  auto on = [&](uint32_t i) { return exact::closest_point_on_segment(p, segments_[i].a, segments_[i].b); };
  const uint32_t i = nearest_filed(segment_cells_, p, [&](uint32_t k) { const Vec3 q = on(k); return dot(q - p, q - p); });
  if (i == UINT32_MAX) return false;
  out = on(i);
  return true;
}

int64_t FeatureCurves::nearest_corner(const Vec3& p) const {
  if (!(radius_ > 0)) return -1;
  const uint32_t i = nearest_filed(corner_cells_, p, [&](uint32_t k) { return dot(corners_[k] - p, corners_[k] - p); });
  return i == UINT32_MAX ? -1 : int64_t(i);
}

}  // namespace hexref
