#include "smooth/crease_fit.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/parallel.h"
#include "exact/point_triangle_distance.h"
#include "features/crease_distance.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/csr.h"
#include "smooth/pinned_vertices.h"
#include "smooth/quality_optimisation.h"
#include "smooth/surface_projection.h"

namespace hexref {

namespace {

struct Sample {
  Vec3 p;
  int object;
  int64_t corner;  // index in the object's corners() when the sample is a feature corner, else -1
};

class CreaseFit {
 public:
  CreaseFit(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureCurves>& curves,
            const SurfaceIndex& surfaces, double tau, const CreaseFitOptions& options, std::vector<FeatureTag>& tags,
            CreaseFitStats& stats)
      : m_(mesh), iface_(iface), curves_(curves), surfaces_(surfaces), tau_(tau), options_(options), tags_(tags),
        stats_(stats),
        hexes_(vertex_hexes(mesh)), pinned_(pinned_vertices(mesh, domain)), distance_(mesh, iface, tau),
        quality_(mesh.hexes.size()) {
    std::vector<double> condition(m_.hexes.size()), ratio(m_.hexes.size());
    parallel_for(size_t(0), m_.hexes.size(), [&](size_t e) {
      const HexPoints x = hex_points(m_, e);
      quality_[e] = scaled_jacobian(x), condition[e] = condition_number(x), ratio[e] = edge_ratio(x);
    });
    mesh_minimum_ = quality_.empty() ? 1 : *std::min_element(quality_.begin(), quality_.end());
    max_condition_ = condition.empty() ? 1 : *std::max_element(condition.begin(), condition.end());
    max_edge_ratio_ = ratio.empty() ? 1 : *std::max_element(ratio.begin(), ratio.end());
    filed_.assign(m_.vertices.size(), kNotFiled);
    for (uint32_t v = 0; v < m_.vertices.size(); ++v)
      if (iface_.vertex_object[v] >= 0 && !pinned_[v]) file_vertex(v);
    for (size_t k = 0; k < curves_.size(); ++k) {
      const FeatureCurves& c = curves_[k];
      for (const Vec3& p : crease_samples(c, 0.25 * tau_)) {
        const int64_t corner = c.nearest_corner(p);
        const bool at_corner = corner >= 0 && norm(c.corners()[corner] - p) <= 1e-9 * tau_;
        samples_.push_back({p, static_cast<int>(k), at_corner ? corner : -1});
      }
    }
    stats_.samples = static_cast<int64_t>(samples_.size());
  }

  // One round: up to options.passes sweeps over the samples that were far at its start; the vertices it moved
  // (ascending).
  std::vector<uint32_t> round() {
    std::vector<uint32_t> far;
    for (size_t i = 0; i < samples_.size(); ++i)
      if (distance_(samples_[i].p) > options_.goal * tau_) far.push_back(static_cast<uint32_t>(i));
    std::vector<int> moved_in(m_.vertices.size(), -1);  // the last pass that moved the vertex
    std::vector<uint32_t> moved;
    for (int pass = 0; pass < options_.passes; ++pass) {
      ++stats_.passes_performed;
      int64_t moves = 0;
      std::vector<uint32_t> again;  // the samples to try in the next pass
      for (uint32_t i : far) {
        const Sample& s = samples_[i];
        const double d = distance_(s.p);
        if (!(d > options_.goal * tau_)) continue;
        bool skipped = false;  // a candidate already moved in this pass (it may move for this sample next pass)
        for (uint32_t v : candidates(s)) {
          if (moved_in[v] == pass) {
            skipped = true;
            continue;
          }
          if (!pull(v, s, d)) continue;
          if (moved_in[v] < 0) moved.push_back(v);
          moved_in[v] = pass, ++moves, skipped = true;
          if (!tags_.empty() && tags_[v] == FeatureTag::Smooth)
            tags_[v] = s.corner >= 0 ? FeatureTag::Corner : FeatureTag::Edge;
          moved_vertex(v);
          break;
        }
        // A sample none of whose candidates could move waits for the next round (the optimisation in between
        // changes the hexes the gate looks at; the passes of this round hardly do).
        if (skipped) again.push_back(i);
      }
      far = std::move(again);
      if (moves == 0) break;
    }
    std::sort(moved.begin(), moved.end());
    return moved;
  }

  // The hexes within two hex rings of the vertices (per hex: 1 when inside).
  std::vector<char> hexes_near(const std::vector<uint32_t>& vertices) const {
    std::vector<char> ring(m_.hexes.size(), 0), out(m_.hexes.size(), 0);
    for (uint32_t v : vertices)
      for (uint32_t i = hexes_.start[v]; i < hexes_.start[v + 1]; ++i) ring[hexes_.items[i]] = 1;
    for (size_t e = 0; e < ring.size(); ++e)
      if (ring[e])
        for (uint32_t u : m_.hexes[e])
          for (uint32_t i = hexes_.start[u]; i < hexes_.start[u + 1]; ++i) out[hexes_.items[i]] = 1;
    return out;
  }

  const Csr& hexes_around() const { return hexes_; }
  double max_condition() const { return max_condition_; }
  double max_edge_ratio() const { return max_edge_ratio_; }

  int64_t count_far() const {
    int64_t far = 0;
    for (const Sample& s : samples_) far += distance_(s.p) > options_.goal * tau_;
    return far;
  }

  // The vertices of the hexes flagged, with their positions (before another stage moves them).
  std::vector<std::pair<uint32_t, Vec3>> positions_in(const std::vector<char>& hexes) const {
    std::vector<uint32_t> vertices;
    for (size_t e = 0; e < hexes.size(); ++e)
      if (hexes[e])
        for (uint32_t v : m_.hexes[e]) vertices.push_back(v);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::vector<std::pair<uint32_t, Vec3>> out;
    for (uint32_t v : vertices) out.push_back({v, m_.vertices[v]});
    return out;
  }

  // After another stage moved some of these vertices: the search structures, the hex qualities and the mesh's
  // minimum follow them.
  void refresh(const std::vector<std::pair<uint32_t, Vec3>>& before) {
    for (const auto& [v, x] : before)
      if (!(m_.vertices[v] == x)) {
        if (filed_[v] != kNotFiled) moved_vertex(v);
        update_quality(v);
      }
    mesh_minimum_ = quality_.empty() ? 1 : *std::min_element(quality_.begin(), quality_.end());
  }

 private:
  static constexpr int kCandidates = 8;
  static constexpr int kHalvings = 5;  // fractions 1, 1/2, ..., 1/32

  // The vertex grid's cells have the side of the candidates' search radius, 3 tau_r.
  int64_t cell(double x) const { return static_cast<int64_t>(std::floor(x / (3 * tau_))); }
  static int64_t key(int64_t i, int64_t j, int64_t k) {
    constexpr int64_t kSpan = int64_t(1) << 21;
    auto w = [&](int64_t x) { return ((x % kSpan) + kSpan) % kSpan; };
    return (w(i) << 42) | (w(j) << 21) | w(k);
  }

  void file_vertex(uint32_t v) {
    const Vec3& x = m_.vertices[v];
    filed_[v] = key(cell(x.x), cell(x.y), cell(x.z));
    grid_[filed_[v]].push_back(v);
  }

  void moved_vertex(uint32_t v) {
    distance_.moved(v);
    const Vec3& x = m_.vertices[v];
    if (key(cell(x.x), cell(x.y), cell(x.z)) == filed_[v]) return;
    std::vector<uint32_t>& list = grid_[filed_[v]];
    list.erase(std::find(list.begin(), list.end(), v));
    file_vertex(v);
  }

  // The movable interface vertices of the sample's object within 3 tau_r, nearest first (ties: lower id).
  std::vector<uint32_t> candidates(const Sample& s) const {
    std::vector<std::pair<double, uint32_t>> near;
    const int64_t ci = cell(s.p.x), cj = cell(s.p.y), ck = cell(s.p.z);
    for (int64_t i = -1; i <= 1; ++i)
      for (int64_t j = -1; j <= 1; ++j)
        for (int64_t k = -1; k <= 1; ++k) {
          const auto it = grid_.find(key(ci + i, cj + j, ck + k));
          if (it == grid_.end()) continue;
          for (uint32_t v : it->second) {
            const double d = norm(m_.vertices[v] - s.p);
            if (iface_.vertex_object[v] == s.object && d <= 3 * tau_) near.push_back({d, v});
          }
        }
    std::sort(near.begin(), near.end());
    std::vector<uint32_t> out;
    for (size_t i = 0; i < near.size() && i < static_cast<size_t>(kCandidates); ++i) out.push_back(near[i].second);
    return out;
  }

  // The distance from p to the interface edges at v, with v at x.
  double distance_via(uint32_t v, const Vec3& x, const Vec3& p) const {
    double best = INFINITY;
    for (uint32_t i = iface_.vertex_quad_start[v]; i < iface_.vertex_quad_start[v + 1]; ++i) {
      const InterfaceQuad& q = iface_.quads[iface_.vertex_quads[i]];
      for (int c = 0; c < 4; ++c)
        if (q.v[c] == v)
          for (int side : {1, 3})
            best = std::min(best, norm(exact::closest_point_on_segment(p, x, m_.vertices[q.v[(c + side) % 4]]) - p));
    }
    return best;
  }

  double surface_distance(uint32_t v, const Vec3& x) const {
    return norm(x - project_onto_surface(surfaces_, iface_.vertex_object[v], x));
  }

  std::vector<Vec3> targets(uint32_t v, const Sample& s) const {
    const FeatureCurves& c = curves_[s.object];
    if (s.corner >= 0) return {c.corners()[s.corner]};
    std::vector<Vec3> out;
    Vec3 on_curve;
    if (c.nearest_point(m_.vertices[v], on_curve)) out.push_back(on_curve);
    out.push_back(s.p);
    return out;
  }

  // Moves v by the largest admissible fraction towards a target (see the header); true when it moved.
  bool pull(uint32_t v, const Sample& s, double sample_distance) {
    const Vec3 start = m_.vertices[v];
    double allowed = -1;  // max(tau_r, v's distance to its surface), computed when first needed
    // Each hex around v may drop to min(its value, max(min_quality, the mesh's minimum)), then to the mesh's
    // minimum; its condition number and edge ratio may not rise above max(its value, the mesh's maximum).
    MoveGate gate(m_, GateRule{options_.min_quality > 0, std::max(options_.min_quality, mesh_minimum_),
                               max_condition_, max_edge_ratio_});
    const std::vector<Vec3> goals = targets(v, s);
    for (int tier = 0; tier < 2; ++tier) {
      if (tier == 1) {
        if (!gate.watching() || !(options_.min_quality > mesh_minimum_)) break;  // else the first tier had this bound
        gate.relax(mesh_minimum_);
      }
      for (const Vec3& goal : goals) {
        double t = 1;
        for (int k = 0; k <= kHalvings; ++k, t *= 0.5) {
          const Vec3 p = start + t * (goal - start);
          if (!(distance_via(v, p, s.p) < sample_distance)) continue;
          // The goal lies on the surface (a crease point), so p is within |p - goal| of it; the projection
          // (the costly part) only when that does not settle it.
          if ((1 - t) * norm(goal - start) + 1e-9 * tau_ > tau_) {
            if (allowed < 0) allowed = std::max(tau_, surface_distance(v, start));
            if (surface_distance(v, p) > allowed) continue;
          }
          if (!gate.watching()) gate.watch(hexes_.of(v).first, hexes_.of(v).second);
          m_.vertices[v] = p;
          if (gate.passes()) {
            ++(k == 0 ? stats_.moves_full : stats_.moves_partial);
            update_quality(v);
            return true;
          }
        }
      }
    }
    m_.vertices[v] = start;
    return false;
  }

  void update_quality(uint32_t v) {
    for (uint32_t i = hexes_.start[v]; i < hexes_.start[v + 1]; ++i)
      quality_[hexes_.items[i]] = scaled_jacobian(hex_points(m_, hexes_.items[i]));
  }

  HexMesh& m_;
  const InterfaceSet& iface_;
  const std::vector<FeatureCurves>& curves_;
  const SurfaceIndex& surfaces_;
  const double tau_;
  const CreaseFitOptions& options_;
  std::vector<FeatureTag>& tags_;
  CreaseFitStats& stats_;
  const Csr hexes_;  // the hexes around each vertex
  const std::vector<char> pinned_;
  std::vector<Sample> samples_;
  InterfaceEdgeDistance distance_;  // kept current through moved_vertex()
  std::vector<double> quality_;  // per hex, its scaled Jacobian (kept current)
  double mesh_minimum_ = 1;      // their minimum (neither the moves nor the optimisation lower it)
  double max_condition_ = 1, max_edge_ratio_ = 1;  // the mesh's, before the fit
  static constexpr int64_t kNotFiled = INT64_MIN;
  std::vector<int64_t> filed_;  // per vertex: the grid cell it is filed in, kNotFiled if it cannot move
  std::unordered_map<int64_t, std::vector<uint32_t>> grid_;  // movable interface vertices by cell of side 3 tau_r
};

}  // namespace

void fit_creases(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureCurves>& curves,
                 const SurfaceIndex& surfaces, double tau, const CreaseFitOptions& options,
                 const OptimiseOptions& optimise, std::vector<FeatureTag>& tags, CreaseFitStats& stats) {
  if (options.rounds <= 0 || options.passes <= 0 || curves.empty()) return;
  CreaseFit fit(mesh, domain, iface, curves, surfaces, tau, options, tags, stats);
  stats.far_before = fit.count_far();
  stats.min_scaled_jacobian_before = minimum_scaled_jacobian(mesh);
  for (int round = 0; round < options.rounds; ++round) {
    ++stats.rounds_performed;
    const std::vector<uint32_t> moved = fit.round();
    if (moved.empty()) break;
    if (optimise.sweeps > 0) {
      const std::vector<char> focus = fit.hexes_near(moved);
      const auto before = fit.positions_in(focus);
      OptimiseOptions capped = optimise;
      capped.max_condition = fit.max_condition(), capped.max_edge_ratio = fit.max_edge_ratio();
      OptimiseStats again;
      optimise_worst_hexes(mesh, domain, iface, tags, surfaces, capped, again, curves, focus, &fit.hexes_around());
      stats.optimiser_moves += again.moves_kept;
      fit.refresh(before);
    }
  }
  stats.far_after = fit.count_far();
  stats.min_scaled_jacobian_after = minimum_scaled_jacobian(mesh);
}

}  // namespace hexref
