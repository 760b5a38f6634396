#include "smooth/quality_optimisation.h"

#include "core/parallel.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/csr.h"
#include "smooth/optimiser.h"
#include "smooth/pinned_vertices.h"
#include "smooth/surface_projection.h"

namespace hexref {

namespace detail {

Optimiser::Optimiser(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
                     const SurfaceIndex& surfaces, const OptimiseOptions& options, OptimiseStats& stats,
                     const std::vector<FeatureCurves>& curves, const Csr* around)
    : m_(mesh), surfaces_(surfaces), options_(options), stats_(stats), own_(around ? Csr{} : vertex_hexes(mesh)),
      start_((around ? *around : own_).start), items_((around ? *around : own_).items), curves_(curves) {
  classify(domain, iface, tags);
}

// Gauss-Seidel: worst hex first (then hex index), its vertices in id order, each vertex once per sweep.
void Optimiser::run(const std::vector<char>& focus) {
  std::vector<double> q(m_.hexes.size());
  for (int sweep = 0; sweep < options_.sweeps; ++sweep) {
    parallel_for(size_t(0), m_.hexes.size(), [&](size_t e) {
      q[e] = focus.empty() || focus[e] ? scaled_jacobian(hex_points(m_, e)) : 2;
    });
    std::vector<std::pair<double, uint32_t>> worst;
    for (size_t e = 0; e < q.size(); ++e)
      if (q[e] < options_.target) worst.push_back({q[e], static_cast<uint32_t>(e)});
    if (worst.empty()) break;
    std::sort(worst.begin(), worst.end());
    ++stats_.sweeps_performed;
    std::vector<char> visited(m_.vertices.size(), 0);
    int64_t kept = 0;
    for (const auto& [quality, e] : worst) {
      std::array<uint32_t, 8> corners = m_.hexes[e];
      std::sort(corners.begin(), corners.end());
      for (uint32_t v : corners) {
        if (role_[v] == kStays || visited[v]) continue;
        visited[v] = 1;
        if (local_min(v, m_.vertices[v]) >= options_.target) continue;  // earlier moves already lifted its hexes
        ++stats_.vertices_visited;
        kept += improve(v);
      }
    }
    stats_.moves_kept += kept;
    if (kept == 0) break;
  }
}

// The lift (header): rounds over the hexes near the minimum, their qualities kept up to date move by move.
void Optimiser::lift(const LiftOptions& options, LiftStats& stats) {
  std::vector<double> q(m_.hexes.size());
  parallel_for(size_t(0), m_.hexes.size(), [&](size_t e) { q[e] = scaled_jacobian(hex_points(m_, e)); });
  for (int round = 0; round < options.rounds; ++round) {
    const double minimum = q.empty() ? 2 : *std::min_element(q.begin(), q.end());
    const double bound = std::min(options.target, minimum + options.margin);
    std::vector<std::pair<double, uint32_t>> low;
    for (size_t e = 0; e < q.size(); ++e)
      if (q[e] < bound) low.push_back({q[e], static_cast<uint32_t>(e)});
    if (low.empty()) break;
    std::sort(low.begin(), low.end());
    ++stats.rounds_performed;
    int64_t kept = 0;
    for (const auto& [quality, e] : low) {
      std::array<uint32_t, 8> corners = m_.hexes[e];
      std::sort(corners.begin(), corners.end());
      for (uint32_t v : corners) {
        if (role_[v] == kStays) continue;
        for (int r = 0; r < options.repeats && lift_vertex(v, options); ++r) {
          ++kept;
          for (uint32_t i = start_[v]; i < start_[v + 1]; ++i)
            q[items_[i]] = scaled_jacobian(hex_points(m_, items_[i]));
        }
      }
    }
    stats.moves_kept += kept;
    if (kept > 0) continue;
    // The single moves have stopped: the joint moves, on the hexes still near the minimum (ties across several
    // vertices); then the single moves again where they moved something. So a run without joint moves is a
    // prefix of the run with them, and these only raise the minimum.
    const double after = *std::min_element(q.begin(), q.end());
    std::vector<std::pair<double, uint32_t>> tied;
    for (size_t e = 0; e < q.size(); ++e)
      if (q[e] < std::min(options.target, after + options.group_margin)) tied.push_back({q[e], uint32_t(e)});
    std::sort(tied.begin(), tied.end());
    int64_t joint = 0;
    for (const auto& [quality, e] : tied)
      for (int r = 0; r < options.repeats; ++r) {
        const JointMove move = lift_group(e, options, q);
        if (move == JointMove::None) break;
        ++joint;
        stats.capped_moves_kept += move == JointMove::KeptWithCaps;
      }
    stats.group_moves_kept += joint;
    if (joint == 0) break;
  }
}

void Optimiser::classify(const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags) {
  const size_t n = m_.vertices.size();
  role_.assign(n, kVolume);
  const std::vector<Pin> pins = pin_reasons(m_, domain);
  fixed_axes_.assign(n, 0);
  for (size_t v = 0; v < n; ++v) {
    if (pins[v] == Pin::Box && iface.vertex_object[v] < 0) {
      // A box vertex slides in its box face (one plane) or along its box edge (two); a box corner stays.
      const uint8_t on = box_planes(m_.vertices[v], domain);
      if (on != 7) {
        fixed_axes_[v] = on;
        continue;  // kVolume
      }
    }
    if (pins[v] != Pin::None) role_[v] = kStays;
    if (role_[v] == kStays || iface.vertex_object[v] < 0) continue;
    const int object = iface.vertex_object[v];
    const bool smooth = tags.empty() || tags[v] == FeatureTag::Smooth;
    const bool crease = !smooth && tags[v] == FeatureTag::Edge && object < static_cast<int>(curves_.size());
    role_[v] = smooth || crease ? object : kStays;
    if (crease) guarded_.push_back(static_cast<uint32_t>(v));
  }
}

// The smallest scaled Jacobian of the hexes around v with v at p (which = the hex attaining it).
double Optimiser::local_min(uint32_t v, const Vec3& p, uint32_t* which) const {
  double worst = 2;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
    HexPoints x = hex_points(m_, items_[i]);
    for (int k = 0; k < 8; ++k)
      if (m_.hexes[items_[i]][k] == v) x[k] = p;
    const double s = scaled_jacobian(x);
    if (s < worst) {
      worst = s;
      if (which) *which = items_[i];
    }
  }
  return worst;
}

// Whether every hex around v, with v at p, has a scaled Jacobian above floor; stops at the first that has not
// (tried first: hint, the likeliest to fail). When true, *minimum is their smallest, exactly local_min(v, p).
bool Optimiser::all_above(uint32_t v, const Vec3& p, double floor, uint32_t hint, double* minimum) const {
  double worst = hex_quality_with(hint, v, p);
  if (!(worst > floor)) return false;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
    if (items_[i] == hint) continue;
    const double s = hex_quality_with(items_[i], v, p);
    if (!(s > floor)) return false;
    worst = std::min(worst, s);
  }
  *minimum = std::min(worst, 2.0);
  return true;
}

double Optimiser::hex_quality_with(uint32_t e, uint32_t v, const Vec3& p) const {
  HexPoints x = hex_points(m_, e);
  for (int k = 0; k < 8; ++k)
    if (m_.hexes[e][k] == v) x[k] = p;
  return scaled_jacobian(x);
}

double Optimiser::mean_edge_length(uint32_t v) const {
  double sum = 0;
  int count = 0;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
    const Hex& h = m_.hexes[items_[i]];
    for (const auto& edge : kHexEdges)
      if (h[edge[0]] == v || h[edge[1]] == v) sum += norm(m_.vertices[h[edge[0]]] - m_.vertices[h[edge[1]]]), ++count;
  }
  return count ? sum / count : 0;
}

// The distance from p to the creases of v's object (INFINITY beyond the curves' radius).
double Optimiser::crease_distance(uint32_t v, const Vec3& p) const {
  Vec3 q;
  return curves_[role_[v]].nearest_point(p, q) ? norm(q - p) : INFINITY;
}

Vec3 Optimiser::place(uint32_t v, const Vec3& p) const {
  if (role_[v] >= 0) return project_onto_surface(surfaces_, role_[v], p);
  Vec3 q = p;
  for (int a = 0; a < 3; ++a)
    if (fixed_axes_[v] & (1u << a)) q[a] = m_.vertices[v][a];  // its box plane, exactly
  return q;
}

// The best pattern-search position for v (largest step first; the first step length with an improving
// direction is taken) and its gain in the minimum scaled Jacobian of v's hexes (0: no improving move).
double Optimiser::best_move(uint32_t v, Vec3& out) const {
  const Vec3 start = m_.vertices[v];
  out = start;
  uint32_t worst_hex = 0;
  const double f0 = local_min(v, start, &worst_hex);
  const double h = mean_edge_length(v);
  if (!(h > 0)) return 0;
  std::vector<Vec3> directions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const Vec3 gradient = quality_gradient(worst_hex, v, start, 1e-4 * h);
  if (norm(gradient) > 0) directions.push_back((1.0 / norm(gradient)) * gradient);
  double best = f0;
  const bool guarded = std::binary_search(guarded_.begin(), guarded_.end(), v);
  const double crease_before = guarded ? crease_distance(v, start) : 0;
  for (double step = 0.25 * h; step >= h / 32 && !(best > f0); step *= 0.5)
    for (const Vec3& d : directions) {
      const Vec3 p = place(v, start + step * d);
      if (guarded && crease_distance(v, p) > crease_before) continue;
      double f;
      if (all_above(v, p, best, worst_hex, &f)) best = f, out = p;
    }
  return best > f0 ? best - f0 : 0;
}

// The gradient of hex e's scaled Jacobian in v's position (central differences, step eps).
Vec3 Optimiser::quality_gradient(uint32_t e, uint32_t v, const Vec3& at, double eps) const {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 d;
    d[a] = eps;
    g[a] = (hex_quality_with(e, v, at + d) - hex_quality_with(e, v, at - d)) / (2 * eps);
  }
  return g;
}

// Unit directions that raise the minimum of v's lowest hexes (those within margin of the lowest, at most 4):
// each one's gradient, and for each pair the shortest vector of the segment between their gradients (the
// steepest ascent of the pair's minimum) and the sum of their unit gradients.
std::vector<Vec3> Optimiser::ascent_directions(uint32_t v, double lowest, double margin, double eps) const {
  std::vector<std::pair<double, uint32_t>> low;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
    const double s = hex_quality_with(items_[i], v, m_.vertices[v]);
    if (s < lowest + margin) low.push_back({s, items_[i]});
  }
  std::sort(low.begin(), low.end());
  if (low.size() > 4) low.resize(4);
  std::vector<Vec3> g, out;
  for (const auto& entry : low) {
    const Vec3 gi = quality_gradient(entry.second, v, m_.vertices[v], eps);
    if (norm(gi) > 0) g.push_back((1.0 / norm(gi)) * gi), out.push_back(g.back());
  }
  for (size_t i = 0; i < g.size(); ++i)
    for (size_t j = i + 1; j < g.size(); ++j) {
      // a weights b and b weights a: the same vector whichever of the two comes first (a mirrored mesh
      // lists tied hexes in another order)
      const Vec3 &a = g[i], &b = g[j];
      const double ab = dot(a, b), wa = dot(b, b) - ab, wb = dot(a, a) - ab;
      const Vec3 shortest = wa <= 0 ? b : wb <= 0 ? a : wa * a + wb * b;
      for (const Vec3& d : {shortest, a + b})
        if (norm(d) > 1e-12) out.push_back((1.0 / norm(d)) * d);
    }
  return out;
}

// The mean over v's hexes of their scaled Jacobians clamped at target, with v at p.
double Optimiser::clamped_mean(uint32_t v, const Vec3& p, double target) const {
  double sum = 0;
  for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) sum += std::min(hex_quality_with(items_[i], v, p), target);
  return sum / std::max<uint32_t>(1, start_[v + 1] - start_[v]);
}

// The lift's move of v (header): the position, over every step length and direction, with the largest clamped
// mean among those keeping the minimum of v's hexes; kept when the mean rises and the gate passes.
bool Optimiser::lift_vertex(uint32_t v, const LiftOptions& options) {
  const Vec3 start = m_.vertices[v];
  uint32_t worst_hex = 0;
  const double f0 = local_min(v, start, &worst_hex);
  if (!(f0 < options.target)) return false;
  const double h = mean_edge_length(v);
  if (!(h > 0)) return false;
  std::vector<Vec3> directions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : ascent_directions(v, f0, options.margin, 1e-4 * h)) directions.push_back(d);
  const bool guarded = std::binary_search(guarded_.begin(), guarded_.end(), v);
  const double crease_before = guarded ? crease_distance(v, start) : 0;
  const double keep = std::nextafter(f0, -INFINITY);  // all_above is strict: this keeps f0 itself
  const double now = clamped_mean(v, start, options.target) + 1e-9;
  std::vector<std::pair<double, Vec3>> better;  // (clamped mean, position), the best tried first
  for (double step = 0.25 * h; step >= h / 32; step *= 0.5)
    for (const Vec3& d : directions) {
      const Vec3 p = place(v, start + step * d);
      if (guarded && crease_distance(v, p) > crease_before) continue;
      double f;
      if (!all_above(v, p, keep, worst_hex, &f)) continue;
      const double score = clamped_mean(v, p, options.target);
      if (score > now) better.push_back({score, p});
    }
  std::stable_sort(better.begin(), better.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (better.size() > 4) better.resize(4);
  MoveGate gate(m_, GateRule{false, 0, options_.max_condition, options_.max_edge_ratio});
  gate.watch(items_.begin() + start_[v], items_.begin() + start_[v + 1]);
  for (const auto& candidate : better) {
    m_.vertices[v] = candidate.second;
    if (gate.passes()) return true;
  }
  m_.vertices[v] = start;
  return false;
}

// Moves v to its best position when that raises the minimum of its hexes (the search decided it, in floating
// point) and the gate passes: every hex stays certified valid, within the shape caps when they are set.
int Optimiser::improve(uint32_t v) {
  const Vec3 start = m_.vertices[v];
  Vec3 p;
  if (!(best_move(v, p) > 0)) return 0;
  MoveGate gate(m_, GateRule{false, 0, options_.max_condition, options_.max_edge_ratio});
  gate.watch(items_.begin() + start_[v], items_.begin() + start_[v + 1]);
  m_.vertices[v] = p;
  if (gate.passes()) return 1;
  m_.vertices[v] = start;
  return 0;
}

}  // namespace detail

void optimise_worst_hexes(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                          const std::vector<FeatureTag>& tags, const SurfaceIndex& surfaces, const OptimiseOptions& options,
                          OptimiseStats& stats, const std::vector<FeatureCurves>& curves,
                          const std::vector<char>& focus, const Csr* around) {
  if (focus.empty()) stats.min_scaled_jacobian_before = minimum_scaled_jacobian(mesh);
  if (options.sweeps > 0) detail::Optimiser(mesh, domain, iface, tags, surfaces, options, stats, curves, around).run(focus);
  if (focus.empty()) stats.min_scaled_jacobian_after = minimum_scaled_jacobian(mesh);
}

void lift_minimum(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
                  const SurfaceIndex& surfaces, const LiftOptions& options, LiftStats& stats,
                  const std::vector<FeatureCurves>& curves) {
  stats.min_scaled_jacobian_before = minimum_scaled_jacobian(mesh);
  if (options.rounds > 0) {
    // The scaled Jacobian lets a hex be squashed flat: no hex may end above the mesh's condition number and edge
    // ratio before the lift (or its own, when higher).
    OptimiseOptions shape;
    for (size_t e = 0; e < mesh.hexes.size(); ++e) {
      const HexShape s = hex_shape(hex_points(mesh, e));
      shape.max_condition = std::max(shape.max_condition, s.condition);
      shape.max_edge_ratio = std::max(shape.max_edge_ratio, s.edge_ratio);
    }
    OptimiseStats unused;
    detail::Optimiser(mesh, domain, iface, tags, surfaces, shape, unused, curves, nullptr).lift(options, stats);
  }
  stats.min_scaled_jacobian_after = minimum_scaled_jacobian(mesh);
}

}  // namespace hexref
