#include "features/feature_capture.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "exact/point_triangle_distance.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"

namespace hexref {

namespace {

double distance_to_chain(const std::vector<Vec3>& chain, const Vec3& p) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < chain.size(); ++i)
    best = std::min(best, norm(exact::closest_point_on_segment(p, chain[i], chain[i + 1]) - p));
  return best;
}

Vec3 closest_on_chain(const std::vector<Vec3>& chain, const Vec3& p) {
  double best = INFINITY;
  Vec3 out = chain.front();
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    const Vec3 q = exact::closest_point_on_segment(p, chain[i], chain[i + 1]);
    if (norm(q - p) < best) best = norm(q - p), out = q;
  }
  return out;
}

class Capture {
 public:
  Capture(HexMesh& mesh, const InterfaceSet& iface, double tau, double floor, CaptureStats& stats)
      : m_(mesh), iface_(iface), tau_(tau), floor_(floor), stats_(stats) {
    const size_t n = m_.vertices.size();
    around_.resize(n);
    for (size_t e = 0; e < m_.hexes.size(); ++e)
      for (uint32_t v : m_.hexes[e]) around_[v].push_back(static_cast<uint32_t>(e));
    neighbours_.resize(n);
    for (const InterfaceQuad& q : iface_.quads)
      for (int i = 0; i < 4; ++i) {
        const uint32_t a = q.v[i], b = q.v[(i + 1) % 4];
        if (std::find(neighbours_[a].begin(), neighbours_[a].end(), b) == neighbours_[a].end()) neighbours_[a].push_back(b);
        if (std::find(neighbours_[b].begin(), neighbours_[b].end(), a) == neighbours_[b].end()) neighbours_[b].push_back(a);
      }
    for (auto& list : neighbours_) std::sort(list.begin(), list.end());
    for (uint32_t v = 0; v < n; ++v)
      if (iface_.vertex_object[v] >= 0) grid_[key(m_.vertices[v])].push_back(v);
    tags_.assign(n, FeatureTag::Smooth);
    claimed_.assign(n, 0);
  }

  void crease(int object, const std::vector<Vec3>& chain) {
    ++stats_.creases;
    const bool closed = chain.front() == chain.back();
    const uint32_t start = nearest_vertex(object, chain.front());
    if (start == UINT32_MAX) return;
    std::vector<uint32_t> path;
    if (!closed) {
      const uint32_t end = nearest_vertex(object, chain.back());
      if (end == UINT32_MAX || end == start) return;
      path = shortest_path(object, chain, start, end, {});
    } else {
      const uint32_t middle = nearest_vertex(object, chain[chain.size() / 2]);
      if (middle == UINT32_MAX || middle == start) return;
      path = shortest_path(object, chain, start, middle, {});
      if (path.empty()) return;
      const std::vector<uint32_t> back = shortest_path(object, chain, middle, start, {path.begin() + 1, path.end() - 1});
      if (back.empty()) return;
      path.insert(path.end(), back.begin() + 1, back.end() - 1);
    }
    if (path.empty()) return;
    ++stats_.creases_captured;
    std::vector<std::pair<uint32_t, Vec3>> moves;
    for (size_t i = 0; i < path.size(); ++i) {
      const uint32_t v = path[i];
      const bool end = !closed && (i == 0 || i + 1 == path.size());
      if (!claimed_[v]) {
        claimed_[v] = 1;
        moves.push_back({v, end ? (i == 0 ? chain.front() : chain.back()) : closest_on_chain(chain, m_.vertices[v])});
      }
      tags_[v] = end || tags_[v] == FeatureTag::Corner ? FeatureTag::Corner : FeatureTag::Edge;
    }
    move_together(moves);
  }

  std::vector<FeatureTag> tags() { return std::move(tags_); }

 private:
  int64_t key(const Vec3& p) const { return key_of(cell(p.x), cell(p.y), cell(p.z)); }
  int64_t cell(double x) const { return static_cast<int64_t>(std::floor(x / tau_)); }
  static int64_t key_of(int64_t i, int64_t j, int64_t k) {
    constexpr int64_t kSpan = int64_t(1) << 20;
    auto w = [&](int64_t x) { return ((x % kSpan) + kSpan) % kSpan; };
    return (w(i) << 40) | (w(j) << 20) | w(k);
  }

  uint32_t nearest_vertex(int object, const Vec3& p) const {
    double best = 1.5 * tau_;
    uint32_t out = UINT32_MAX;
    const int64_t ci = cell(p.x), cj = cell(p.y), ck = cell(p.z);
    for (int64_t di = -2; di <= 2; ++di)
      for (int64_t dj = -2; dj <= 2; ++dj)
        for (int64_t dk = -2; dk <= 2; ++dk) {
          const auto it = grid_.find(key_of(ci + di, cj + dj, ck + dk));
          if (it == grid_.end()) continue;
          for (uint32_t v : it->second) {
            if (iface_.vertex_object[v] != object) continue;
            const double d = norm(m_.vertices[v] - p);
            if (d < best || (d == best && v < out)) best = d, out = v;
          }
        }
    return out;
  }

  // Dijkstra inside the tube; `forbidden` vertices are not entered. Empty when the end is not reached.
  std::vector<uint32_t> shortest_path(int object, const std::vector<Vec3>& chain, uint32_t from, uint32_t to,
                                      const std::vector<uint32_t>& forbidden) const {
    std::unordered_map<uint32_t, double> near;  // distance to the crease, cached
    auto d = [&](uint32_t v) {
      auto [it, fresh] = near.try_emplace(v, 0.0);
      if (fresh) it->second = distance_to_chain(chain, m_.vertices[v]);
      return it->second;
    };
    std::unordered_map<uint32_t, std::pair<double, uint32_t>> best;  // vertex -> (cost, previous)
    using Item = std::pair<double, uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    best[from] = {0, UINT32_MAX};
    queue.push({0, from});
    const double tube = 1.5 * tau_;
    while (!queue.empty()) {
      const auto [cost, v] = queue.top();
      queue.pop();
      if (cost > best[v].first) continue;
      if (v == to) break;
      for (uint32_t u : neighbours_[v]) {
        if (iface_.vertex_object[u] != object || d(u) > tube) continue;
        if (std::find(forbidden.begin(), forbidden.end(), u) != forbidden.end()) continue;
        const double c = cost + norm(m_.vertices[u] - m_.vertices[v]) * (1 + 4 * (d(u) + d(v)) / (2 * tau_));
        auto it = best.find(u);
        if (it == best.end() || c < it->second.first) {
          best[u] = {c, v};
          queue.push({c, u});
        }
      }
    }
    if (!best.count(to)) return {};
    std::vector<uint32_t> path;
    for (uint32_t v = to; v != UINT32_MAX; v = best[v].second) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The chain moves as a whole (one vertex alone would kink it); then, as in the smoothing gate, every vertex of a
  // hex that the move gate refuses (not certified valid, or below min(its quality before, floor)) is put back,
  // until no hex is bad.
  void move_together(const std::vector<std::pair<uint32_t, Vec3>>& moves) {
    std::vector<uint32_t> hexes;
    for (const auto& [v, target] : moves) hexes.insert(hexes.end(), around_[v].begin(), around_[v].end());
    std::sort(hexes.begin(), hexes.end());
    hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
    MoveGate gate(m_, GateRule{true, floor_});
    gate.watch(std::move(hexes));
    std::unordered_map<uint32_t, Vec3> old;
    for (const auto& [v, target] : moves) old[v] = m_.vertices[v], m_.vertices[v] = target;
    for (;;) {
      std::vector<uint32_t> undo;
      for (uint32_t e : gate.failing()) {
        for (uint32_t v : m_.hexes[e]) {
          const auto it = old.find(v);
          if (it != old.end() && !(m_.vertices[v] == it->second)) undo.push_back(v);
        }
      }
      if (undo.empty()) break;
      std::sort(undo.begin(), undo.end());
      undo.erase(std::unique(undo.begin(), undo.end()), undo.end());
      for (uint32_t v : undo) m_.vertices[v] = old[v], ++stats_.moves_refused;
    }
    for (const auto& [v, target] : moves) stats_.vertices_moved += m_.vertices[v] == target && !(old[v] == target);
  }

  HexMesh& m_;
  const InterfaceSet& iface_;
  double tau_, floor_;
  CaptureStats& stats_;
  std::vector<std::vector<uint32_t>> around_, neighbours_;
  std::unordered_map<int64_t, std::vector<uint32_t>> grid_;
  std::vector<FeatureTag> tags_;
  std::vector<char> claimed_;
};

}  // namespace

std::vector<FeatureTag> capture_features(HexMesh& mesh, const InterfaceSet& iface,
                                         const std::vector<FeatureCurves>& curves, double tau, double quality_floor,
                                         CaptureStats& stats) {
  Capture capture(mesh, iface, tau, quality_floor, stats);
  for (size_t k = 0; k < curves.size(); ++k)
    for (const auto& chain : curves[k].chains()) capture.crease(static_cast<int>(k), chain);
  return capture.tags();
}

}  // namespace hexref
