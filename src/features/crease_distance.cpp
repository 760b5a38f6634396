#include "features/crease_distance.h"

#include <algorithm>
#include <cmath>

#include "exact/point_triangle_distance.h"

namespace hexref {

InterfaceEdgeDistance::InterfaceEdgeDistance(const HexMesh& mesh, const InterfaceSet& iface, double cell_size)
    : mesh_(mesh), cell_(cell_size), lo_{INT64_MAX, INT64_MAX, INT64_MAX}, hi_{INT64_MIN, INT64_MIN, INT64_MIN} {
  for (const InterfaceQuad& q : iface.quads)
    for (int i = 0; i < 4; ++i)
      if (q.v[i] < q.v[(i + 1) % 4])  // each edge once (a closed interface has both orders)
        edges_.push_back({q.v[i], q.v[(i + 1) % 4]});
  for (size_t e = 0; e < edges_.size(); ++e) file(static_cast<uint32_t>(e));
}

void InterfaceEdgeDistance::file(uint32_t edge) {
  const Vec3& a = mesh_.vertices[edges_[edge].first];
  const Vec3& b = mesh_.vertices[edges_[edge].second];
  int64_t from[3], to[3];
  for (int d = 0; d < 3; ++d) {
    from[d] = cell(std::min(a[d], b[d])), to[d] = cell(std::max(a[d], b[d]));
    lo_[d] = std::min(lo_[d], from[d]), hi_[d] = std::max(hi_[d], to[d]);
  }
  for (int64_t i = from[0]; i <= to[0]; ++i)
    for (int64_t j = from[1]; j <= to[1]; ++j)
      for (int64_t k = from[2]; k <= to[2]; ++k) {
        std::vector<uint32_t>& list = cells_[key(i, j, k)];
        if (list.empty() || list.back() != edge) list.push_back(edge);
      }
}

void InterfaceEdgeDistance::moved(uint32_t v) {
  if (edge_start_.empty()) {
    edge_start_.assign(mesh_.vertices.size() + 1, 0);
    for (const auto& [a, b] : edges_) ++edge_start_[a + 1], ++edge_start_[b + 1];
    for (size_t u = 0; u < mesh_.vertices.size(); ++u) edge_start_[u + 1] += edge_start_[u];
    vertex_edges_.resize(edge_start_.back());
    std::vector<uint32_t> fill(edge_start_.begin(), edge_start_.end() - 1);
    for (size_t e = 0; e < edges_.size(); ++e)
      vertex_edges_[fill[edges_[e].first]++] = static_cast<uint32_t>(e),
      vertex_edges_[fill[edges_[e].second]++] = static_cast<uint32_t>(e);
  }
  for (uint32_t i = edge_start_[v]; i < edge_start_[v + 1]; ++i) file(vertex_edges_[i]);
}

int64_t InterfaceEdgeDistance::cell(double x) const { return static_cast<int64_t>(std::floor(x / cell_)); }

int64_t InterfaceEdgeDistance::key(int64_t i, int64_t j, int64_t k) const {
  constexpr int64_t kSpan = int64_t(1) << 21;
  auto w = [&](int64_t x) { return ((x % kSpan) + kSpan) % kSpan; };
  return (w(i) << 42) | (w(j) << 21) | w(k);
}

// Ring r holds the cells at Chebyshev distance r from p's cell; after it, an unseen edge lies entirely outside
// the cube of cells within r, hence farther than r cells from p. The search ends when the rings cover the
// filed range.
double InterfaceEdgeDistance::operator()(const Vec3& p) const {
  double best = INFINITY;
  if (edges_.empty()) return best;
  const int64_t c[3] = {cell(p.x), cell(p.y), cell(p.z)};
  int64_t last = 0;
  for (int d = 0; d < 3; ++d) last = std::max({last, c[d] - lo_[d], hi_[d] - c[d]});
  for (int64_t r = 0; r <= last; ++r) {
    for (int64_t i = -r; i <= r; ++i)
      for (int64_t j = -r; j <= r; ++j)
        for (int64_t k = -r; k <= r; ++k) {
          if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != r) continue;
          const auto it = cells_.find(key(c[0] + i, c[1] + j, c[2] + k));
          if (it == cells_.end()) continue;
          for (uint32_t e : it->second) {
            const Vec3& a = mesh_.vertices[edges_[e].first];
            const Vec3& b = mesh_.vertices[edges_[e].second];
            best = std::min(best, norm(exact::closest_point_on_segment(p, a, b) - p));
          }
        }
    if (best <= static_cast<double>(r) * cell_) break;
  }
  return best;
}

std::vector<Vec3> crease_samples(const FeatureCurves& curves, double step) {
  std::vector<Vec3> out;
  for (const FeatureSegment& s : curves.segments()) {
    const int steps = std::max(1, static_cast<int>(std::ceil(norm(s.b - s.a) / step)));
    for (int k = 0; k <= steps; ++k) out.push_back(s.a + (double(k) / steps) * (s.b - s.a));
  }
  return out;
}

std::vector<Vec3> crease_samples(const std::vector<FeatureCurves>& curves, double step) {
  std::vector<Vec3> out;
  for (const FeatureCurves& c : curves) {
    const std::vector<Vec3> one = crease_samples(c, step);
    out.insert(out.end(), one.begin(), one.end());
  }
  return out;
}

CreaseDistance measure_crease_distance(const std::vector<FeatureCurves>& curves, const HexMesh& mesh,
                                       const InterfaceSet& iface, double tau) {
  const InterfaceEdgeDistance distance(mesh, iface, tau);
  CreaseDistance d;
  double sum = 0;
  for (const Vec3& p : crease_samples(curves, 0.25 * tau)) {
    const double x = distance(p);
    d.max = std::max(d.max, x);
    sum += x;
    d.over_tau += x > tau;
    ++d.samples;
  }
  d.mean = d.samples ? sum / d.samples : 0;
  return d;
}

}  // namespace hexref
