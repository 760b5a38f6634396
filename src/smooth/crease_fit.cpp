#include "smooth/crease_fit.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "exact/point_triangle_distance.h"
#include "features/crease_distance.h"
#include "quality/jacobian.h"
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
        hexes_(vertex_hexes(mesh)), pinned_(pinned_vertices(mesh, domain)) {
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

  // One round: up to options.passes sweeps over the samples; the number of moves.
  int64_t round() {
    mesh_minimum_ = minimum_scaled_jacobian(m_);
    int64_t moves = 0;
    for (int pass = 0; pass < options_.passes; ++pass) {
      ++stats_.passes_performed;
      const int64_t moved = sweep();
      if (moved == 0) break;
      moves += moved;
    }
    return moves;
  }

  int64_t count_far() const {
    const InterfaceEdgeDistance distance(m_, iface_, tau_);
    int64_t far = 0;
    for (const Sample& s : samples_) far += distance(s.p) > options_.goal * tau_;
    return far;
  }

 private:
  static constexpr int kCandidates = 4;
  static constexpr int kHalvings = 5;  // fractions 1, 1/2, ..., 1/32

  int64_t sweep() {
    InterfaceEdgeDistance distance(m_, iface_, tau_);
    file_vertices();
    std::vector<char> moved(m_.vertices.size(), 0);
    int64_t moves = 0;
    for (const Sample& s : samples_) {
      const double d = distance(s.p);
      if (!(d > options_.goal * tau_)) continue;
      for (uint32_t v : candidates(s)) {
        if (moved[v] || !pull(v, s, d)) continue;
        moved[v] = 1, ++moves;
        if (!tags_.empty() && tags_[v] == FeatureTag::Smooth) tags_[v] = s.corner >= 0 ? FeatureTag::Corner : FeatureTag::Edge;
        distance.moved(v);
        break;
      }
    }
    return moves;
  }

  int64_t cell(double x) const { return static_cast<int64_t>(std::floor(x / tau_)); }
  static int64_t key(int64_t i, int64_t j, int64_t k) {
    constexpr int64_t kSpan = int64_t(1) << 21;
    auto w = [&](int64_t x) { return ((x % kSpan) + kSpan) % kSpan; };
    return (w(i) << 42) | (w(j) << 21) | w(k);
  }

  void file_vertices() {
    grid_.clear();
    for (uint32_t v = 0; v < m_.vertices.size(); ++v)
      if (iface_.vertex_object[v] >= 0 && !pinned_[v]) {
        const Vec3& x = m_.vertices[v];
        grid_[key(cell(x.x), cell(x.y), cell(x.z))].push_back(v);
      }
  }

  // The movable interface vertices of the sample's object within 3 tau_r, nearest first (ties: lower id).
  std::vector<uint32_t> candidates(const Sample& s) const {
    std::vector<std::pair<double, uint32_t>> near;
    const int64_t ci = cell(s.p.x), cj = cell(s.p.y), ck = cell(s.p.z);
    for (int64_t i = -3; i <= 3; ++i)
      for (int64_t j = -3; j <= 3; ++j)
        for (int64_t k = -3; k <= 3; ++k) {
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
    const double allowed = std::max(tau_, surface_distance(v, start));
    std::vector<double> bound;
    for (uint32_t i = hexes_.start[v]; i < hexes_.start[v + 1]; ++i)
      bound.push_back(std::min(scaled_jacobian(hex_points(m_, hexes_.items[i])), std::max(options_.min_quality, mesh_minimum_)));
    const std::vector<Vec3> goals = targets(v, s);
    for (int tier = 0; tier < 2; ++tier) {
      if (tier == 1) {
        if (!(options_.min_quality > mesh_minimum_)) break;  // otherwise the first tier had this bound
        for (double& b : bound) b = std::min(b, mesh_minimum_);
      }
      for (const Vec3& goal : goals) {
        double t = 1;
        for (int k = 0; k <= kHalvings; ++k, t *= 0.5) {
          const Vec3 p = start + t * (goal - start);
          if (!(distance_via(v, p, s.p) < sample_distance) || surface_distance(v, p) > allowed) continue;
          m_.vertices[v] = p;
          if (admissible(v, bound)) {
            ++(k == 0 ? stats_.moves_full : stats_.moves_partial);
            return true;
          }
        }
      }
    }
    m_.vertices[v] = start;
    return false;
  }

  bool admissible(uint32_t v, const std::vector<double>& bound) const {
    for (uint32_t i = hexes_.start[v]; i < hexes_.start[v + 1]; ++i) {
      const HexPoints x = hex_points(m_, hexes_.items[i]);
      if (!corners_positive_exact(x)) return false;
      if (options_.min_quality > 0 && scaled_jacobian(x) < bound[i - hexes_.start[v]]) return false;
    }
    return true;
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
  std::unordered_map<int64_t, std::vector<uint32_t>> grid_;  // movable interface vertices by cell of side tau_r
  double mesh_minimum_ = 1;
};

}  // namespace

void fit_creases(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureCurves>& curves,
                 const SurfaceIndex& surfaces, double tau, const CreaseFitOptions& options,
                 const OptimiseOptions& optimise, std::vector<FeatureTag>& tags, CreaseFitStats& stats) {
  if (options.rounds <= 0 || options.passes <= 0 || curves.empty()) return;
  CreaseFit fit(mesh, domain, iface, curves, surfaces, tau, options, tags, stats);
  stats.far_before = fit.count_far();
  for (int round = 0; round < options.rounds; ++round) {
    ++stats.rounds_performed;
    if (fit.round() == 0) break;
    if (optimise.sweeps > 0) {
      OptimiseStats again;
      optimise_worst_hexes(mesh, domain, iface, tags, surfaces, optimise, again, curves);
      stats.optimiser_moves += again.moves_kept;
    }
  }
  stats.far_after = fit.count_far();
}

}  // namespace hexref
