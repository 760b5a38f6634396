// The lift's joint moves (smooth/optimiser.h, smooth/quality_optimisation.h LiftOptions::group_margin).
#include <algorithm>
#include <cmath>

#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/optimiser.h"
#include "smooth/steepest_ascent.h"
#include "smooth/surface_projection.h"

namespace hexref::detail {

// The movable vertices of the group around hex e: its own corners and those of the hexes sharing a corner with
// it whose scaled Jacobian is within margin of e's (at most kGroupVertices, ascending ids).
std::vector<uint32_t> Optimiser::group_vertices(uint32_t e, double margin, const std::vector<double>& q) const {
  std::vector<uint32_t> hexes = {e};
  for (uint32_t c : m_.hexes[e])
    for (uint32_t i = start_[c]; i < start_[c + 1]; ++i)
      if (q[items_[i]] < q[e] + margin) hexes.push_back(items_[i]);
  std::sort(hexes.begin(), hexes.end());
  hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
  std::vector<std::pair<double, uint32_t>> ranked;  // e first, then the lowest
  for (uint32_t h : hexes) ranked.push_back({h == e ? -INFINITY : q[h], h});
  std::sort(ranked.begin(), ranked.end());
  std::vector<uint32_t> out;
  for (const auto& entry : ranked) {
    std::vector<uint32_t> add;
    for (uint32_t v : m_.hexes[entry.second])
      if (role_[v] != kStays && std::find(out.begin(), out.end(), v) == out.end() &&
          std::find(add.begin(), add.end(), v) == add.end())
        add.push_back(v);
    if (out.size() + add.size() > kGroupVertices) break;
    out.insert(out.end(), add.begin(), add.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Where a group vertex goes for p, as a displacement from where it is (the distance fit may have left an
// interface vertex off its surface: a joint move keeps that offset instead of undoing it): a crease vertex by
// the move of its nearest crease point, a smooth interface vertex by the move of its projection, the others as
// place().
Vec3 Optimiser::place_in_group(uint32_t v, const Vec3& p) const {
  const Vec3& at = m_.vertices[v];
  if (role_[v] < 0) return place(v, p);
  Vec3 from, to;
  if (!std::binary_search(guarded_.begin(), guarded_.end(), v))
    return at + (project_onto_surface(surfaces_, role_[v], p) - project_onto_surface(surfaces_, role_[v], at));
  if (!curves_[role_[v]].nearest_point(at, from) || !curves_[role_[v]].nearest_point(p, to)) return at;
  return at + (to - from);
}

// The shortest edge of the hexes around v: the joint move's unit for v (a small hex beside long edges limits how
// far v may go).
double Optimiser::shortest_edge(uint32_t v) const {
  double shortest = INFINITY;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
    const Hex& h = m_.hexes[items_[i]];
    for (const auto& edge : kHexEdges) shortest = std::min(shortest, norm(m_.vertices[h[edge[0]]] - m_.vertices[h[edge[1]]]));
  }
  return std::isfinite(shortest) ? shortest : 0;
}

// The hexes around any of the vertices (ascending, once each).
std::vector<uint32_t> Optimiser::hexes_around(const std::vector<uint32_t>& vertices) const {
  std::vector<uint32_t> out;
  for (uint32_t v : vertices) out.insert(out.end(), items_.begin() + start_[v], items_.begin() + start_[v + 1]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double Optimiser::minimum_of(const std::vector<uint32_t>& hexes) const {
  double worst = 2;
  for (uint32_t h : hexes) worst = std::min(worst, scaled_jacobian(hex_points(m_, h)));
  return worst;
}

// The lift's joint move (header): the group's vertices move together along the steepest ascent of the minimum of
// the lowest hexes around them (the shortest vector of the convex hull of their gradients, each vertex's part in
// units of its shortest_edge), the step length that most raises the minimum of all their hexes; kept when
// that minimum strictly rises, no crease vertex moves away from the creases, and the gate passes.
JointMove Optimiser::lift_group(uint32_t e, const LiftOptions& options, std::vector<double>& q) {
  const std::vector<uint32_t> group = group_vertices(e, options.group_margin, q);
  if (group.size() < 2) return JointMove::None;  // one vertex: the single moves' business
  const std::vector<uint32_t> hexes = hexes_around(group);
  double f0 = 2;
  for (uint32_t h : hexes) f0 = std::min(f0, q[h]);
  if (!(f0 < options.target)) return JointMove::None;
  std::vector<uint32_t> low;
  for (uint32_t h : hexes)
    if (q[h] < f0 + options.group_margin) low.push_back(h);
  const size_t n = group.size();
  std::vector<Vec3> start(n);
  std::vector<double> length(n);
  for (size_t j = 0; j < n; ++j) {
    start[j] = m_.vertices[group[j]];
    length[j] = shortest_edge(group[j]);
    if (!(length[j] > 0)) return JointMove::None;
  }
  // Gradients, in the group's coordinates, of every sample of the low hexes within the margin of f0 (the minimum
  // is not smooth where samples tie); central differences through place_in_group().
  std::vector<HexFunction> functions;
  for (uint32_t h : low) {
    const auto s = scaled_jacobian_samples(hex_points(m_, h));
    for (int k = 0; k < 9; ++k)
      if (s[k] < f0 + options.group_margin) functions.push_back({h, k, 0});
  }
  std::vector<std::vector<double>> gradients = function_gradients(group, start, length, functions);
  // First with every vertex of the group; then with the crease vertices held (the steepest ascent seldom follows
  // the crease); then with every interface vertex held (their projection is not smooth across the surface's
  // edges, so their gradients can point where no step rises).
  for (int attempt = 0; attempt < 3; ++attempt) {
    bool held = attempt == 0;
    for (size_t j = 0; j < n && attempt > 0; ++j) {
      const bool hold = attempt == 1 ? std::binary_search(guarded_.begin(), guarded_.end(), group[j])
                                     : role_[group[j]] >= 0;
      if (!hold) continue;
      for (auto& g : gradients) g[3 * j] = g[3 * j + 1] = g[3 * j + 2] = 0;
      held = true;
    }
    if (held && try_group_direction(group, hexes, start, length, gradients, f0, q)) return JointMove::Kept;
  }
  // Last, when these fail and hexes around are near the gate's shape caps (which refuse steps that squash them):
  // the caps' headroom (1 - value / cap, where below kCapMargin) joins the functions that must rise, so the
  // ascent keeps those hexes from getting worse. Only as a fallback: as a function from the start it changed
  // which moves the lift took everywhere (spec/smoothing.md S57+++).
  std::vector<HexFunction> capped;
  for (uint32_t h : hexes) {
    const HexShape shape = hex_shape(hex_points(m_, h));
    const double condition_cap = std::max(shape.condition, options_.max_condition);
    const double ratio_cap = std::max(shape.edge_ratio, options_.max_edge_ratio);
    if (options_.max_condition > 0 && 1 - shape.condition / condition_cap < kCapMargin)
      capped.push_back({h, HexFunction::kCondition, condition_cap});
    if (options_.max_edge_ratio > 0 && 1 - shape.edge_ratio / ratio_cap < kCapMargin)
      capped.push_back({h, HexFunction::kEdgeRatio, ratio_cap});
  }
  if (capped.empty()) return JointMove::None;
  functions.insert(functions.end(), capped.begin(), capped.end());
  gradients = function_gradients(group, start, length, functions);
  return try_group_direction(group, hexes, start, length, gradients, f0, q) ? JointMove::KeptWithCaps
                                                                            : JointMove::None;
}

double Optimiser::function_value(const HexFunction& f) const {
  const HexPoints x = hex_points(m_, f.hex);
  if (f.what < HexFunction::kCondition) return scaled_jacobian_samples(x)[f.what];
  return 1 - (f.what == HexFunction::kCondition ? condition_number(x) : edge_ratio(x)) / f.cap;
}

std::vector<std::vector<double>> Optimiser::function_gradients(const std::vector<uint32_t>& group,
                                                               const std::vector<Vec3>& start,
                                                               const std::vector<double>& length,
                                                               const std::vector<HexFunction>& functions) {
  const size_t n = group.size();
  std::vector<std::vector<double>> gradients(functions.size(), std::vector<double>(3 * n, 0.0));
  for (size_t j = 0; j < n; ++j) {
    const uint32_t v = group[j];
    for (int a = 0; a < 3; ++a) {
      const double eps = 1e-4 * length[j];
      Vec3 d;
      d[a] = eps;
      const Vec3 plus = place_in_group(v, start[j] + d), minus = place_in_group(v, start[j] - d);
      for (size_t i = 0; i < functions.size(); ++i) {
        const Hex& hex = m_.hexes[functions[i].hex];
        if (std::find(hex.begin(), hex.end(), v) == hex.end()) continue;
        m_.vertices[v] = plus;
        const double up = function_value(functions[i]);
        m_.vertices[v] = minus;
        const double down = function_value(functions[i]);
        m_.vertices[v] = start[j];
        gradients[i][3 * j + a] = length[j] * (up - down) / (2 * eps);
      }
    }
  }
  return gradients;
}

// One direction of the joint move (lift_group): the shortest vector of the hull of the gradients, the step
// lengths 1/4 ... 1/4096 of each vertex's unit (shortest_edge), the two best kept to be gated.
bool Optimiser::try_group_direction(const std::vector<uint32_t>& group, const std::vector<uint32_t>& hexes,
                         const std::vector<Vec3>& start, const std::vector<double>& length,
                         const std::vector<std::vector<double>>& gradients, double f0, std::vector<double>& q) {
  const size_t n = group.size();
  const std::vector<double> d = shortest_in_hull(gradients);
  double largest = 0;
  for (size_t j = 0; j < n; ++j)
    largest = std::max(largest, std::sqrt(d[3 * j] * d[3 * j] + d[3 * j + 1] * d[3 * j + 1] + d[3 * j + 2] * d[3 * j + 2]));
  if (!(largest > 1e-9)) return false;  // no direction raises them all: a stationary point of the minimum
  const bool any_guarded = std::any_of(group.begin(), group.end(), [&](uint32_t v) {
    return std::binary_search(guarded_.begin(), guarded_.end(), v);
  });
  std::vector<double> crease_before(n, 0);
  if (any_guarded)
    for (size_t j = 0; j < n; ++j)
      if (std::binary_search(guarded_.begin(), guarded_.end(), group[j]))
        crease_before[j] = crease_distance(group[j], start[j]);
  std::vector<std::pair<double, std::vector<Vec3>>> better;  // (minimum, positions), the best tried first
  for (double step = 0.25; step >= 1.0 / 4096; step *= 0.5) {
    std::vector<Vec3> p(n);
    bool allowed = true;
    for (size_t j = 0; j < n && allowed; ++j) {
      const Vec3 move{d[3 * j], d[3 * j + 1], d[3 * j + 2]};
      if (move[0] == 0 && move[1] == 0 && move[2] == 0) {
        p[j] = start[j];  // held
        continue;
      }
      p[j] = place_in_group(group[j], start[j] + (step * length[j] / largest) * move);
      // Sliding beside a straight crease keeps the distance to it only to rounding: 1e-9 of an edge is allowed.
      if (std::binary_search(guarded_.begin(), guarded_.end(), group[j]) &&
          crease_distance(group[j], p[j]) > crease_before[j] + 1e-9 * length[j])
        allowed = false;
    }
    if (!allowed) continue;
    for (size_t j = 0; j < n; ++j) m_.vertices[group[j]] = p[j];
    const double f = minimum_of(hexes);
    for (size_t j = 0; j < n; ++j) m_.vertices[group[j]] = start[j];
    if (f > f0) better.push_back({f, p});
  }
  std::stable_sort(better.begin(), better.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (better.size() > 2) better.resize(2);
  MoveGate gate(m_, GateRule{false, 0, options_.max_condition, options_.max_edge_ratio});
  gate.watch(hexes);
  for (const auto& candidate : better) {
    for (size_t j = 0; j < n; ++j) m_.vertices[group[j]] = candidate.second[j];
    if (gate.passes()) {
      for (uint32_t h : hexes) q[h] = scaled_jacobian(hex_points(m_, h));
      return true;
    }
  }
  for (size_t j = 0; j < n; ++j) m_.vertices[group[j]] = start[j];
  return false;
}

}  // namespace hexref::detail
