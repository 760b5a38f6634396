#include "smooth/distance_fit.h"

#include <algorithm>
#include <cmath>

#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/csr.h"
#include "smooth/pinned_vertices.h"
#include "smooth/quality_optimisation.h"
#include "smooth/surface_projection.h"

namespace hexref {

namespace {

class DistanceFit {
 public:
  DistanceFit(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
              const std::vector<FeatureCurves>& curves, const SurfaceIndex& surfaces, double tolerance,
              const DistanceFitOptions& options, DistanceFitStats& stats)
      : m_(mesh), domain_(domain), iface_(iface), tags_(tags), curves_(curves), surfaces_(surfaces),
        tolerance_(tolerance), options_(options), stats_(stats) {
    build_vertex_hexes();
    pinned_ = pinned_vertices(m_, domain);
  }

  void run() {
    mesh_minimum_ = minimum_scaled_jacobian(m_);
    const std::vector<uint32_t> far = far_vertices(stats_.max_distance_before);
    stats_.far_before = static_cast<int64_t>(far.size());
    for (int pass = 0; pass < options_.passes && !far.empty(); ++pass) {
      ++stats_.passes_performed;
      int64_t moved = 0;
      for (uint32_t v : far)
        if (!pinned_[v]) moved += pull(v);
      if (moved == 0) break;
    }
    if (options_.group_moves) run_group_passes();
    stats_.far_after = static_cast<int64_t>(far_vertices(stats_.max_distance_after).size());
  }

 private:
  void build_vertex_hexes() {
    Csr around = vertex_hexes(m_);
    start_ = std::move(around.start);
    items_ = std::move(around.items);
  }

  // The interface vertices farther than the tolerance from their own surface (ascending), and the largest distance.
  std::vector<uint32_t> far_vertices(double& max_distance) const {
    std::vector<uint32_t> far;
    max_distance = 0;
    for (size_t v = 0; v < m_.vertices.size(); ++v) {
      const int object = iface_.vertex_object[v];
      if (object < 0) continue;
      const double d = distance(static_cast<uint32_t>(v), m_.vertices[v]);
      max_distance = std::max(max_distance, d);
      if (d > tolerance_) far.push_back(static_cast<uint32_t>(v));
    }
    return far;
  }

  double distance(uint32_t v, const Vec3& p) const {
    return norm(p - project_onto_surface(surfaces_, iface_.vertex_object[v], p));
  }

  // Where v is pulled, in order: for a feature corner the nearest input corner, for a feature vertex the nearest
  // point of the feature curves, then for every vertex the nearest point of its surface.
  std::vector<Vec3> targets(uint32_t v) const {
    const int object = iface_.vertex_object[v];
    const Vec3& x = m_.vertices[v];
    std::vector<Vec3> out;
    const FeatureTag tag = tags_.empty() ? FeatureTag::Smooth : tags_[v];
    if (tag != FeatureTag::Smooth && object < static_cast<int>(curves_.size())) {
      const FeatureCurves& c = curves_[object];
      const int64_t k = tag == FeatureTag::Corner ? c.nearest_corner(x) : -1;
      if (k >= 0) out.push_back(c.corners()[k]);
      Vec3 on_curve;
      if (c.nearest_point(x, on_curve)) out.push_back(on_curve);
    }
    out.push_back(project_onto_surface(surfaces_, object, x));
    return out;
  }

  // Moves v by the largest admissible fraction towards a target that brings it closer to its surface; 1 when it
  // moved.
  int pull(uint32_t v) {
    const Vec3 start = m_.vertices[v];
    const double before = distance(v, start);
    if (!(before > tolerance_)) return 0;
    // First each hex may drop to min(its value, the floor); when no move passes, to the mesh's minimum before
    // the fit (so that minimum still cannot decrease).
    MoveGate gate(m_, rule());
    gate.watch(items_.begin() + start_[v], items_.begin() + start_[v + 1]);
    for (int tier = 0; tier < 2; ++tier) {
      if (tier == 1) {
        if (!(options_.min_quality > 0)) break;
        gate.relax(mesh_minimum_);
      }
      for (const Vec3& goal : targets(v)) {
        double t = 1;
        for (int k = 0; k <= kHalvings; ++k, t *= 0.5) {
          const Vec3 p = start + t * (goal - start);
          if (!(distance(v, p) < before)) continue;
          m_.vertices[v] = p;
          if (gate.passes()) {
            ++(k == 0 ? stats_.moves_full : stats_.moves_partial);
            return 1;
          }
        }
      }
    }
    m_.vertices[v] = start;
    return 0;
  }

  // The vertices still far after the single-vertex passes: each moves together with a group of its neighbours
  // (group_moves in distance_fit.h), `passes` times; a vertex the single moves brought within the tolerance is
  // not touched, so meshes whose fit already succeeds are unchanged.
  void run_group_passes() {
    double ignored;
    std::vector<uint32_t> far = far_vertices(ignored);
    for (int pass = 0; pass < options_.passes && !far.empty(); ++pass) {
      int64_t moved = 0;
      for (uint32_t v : far)
        if (!pinned_[v]) moved += pull_group(v);
      if (moved == 0) break;
      std::erase_if(far, [&](uint32_t v) { return !(distance(v, m_.vertices[v]) > tolerance_); });
      if (!far.empty()) reoptimise_around_moves();  // only to make room for the next pass
    }
  }

  // The local optimisation (quality_optimisation.h, its default options) on the hexes within two rings of the
  // vertices the group moves displaced: it raises the hexes the moves bent down to their bound, which makes room
  // for the next pass. It never lowers the mesh's minimum and moves interface vertices only onto their surface.
  void reoptimise_around_moves() {
    std::vector<char> focus(m_.hexes.size(), 0);
    std::vector<uint32_t> seed;
    seed.swap(group_moved_);
    for (int k = 0; k < 2; ++k) {
      std::vector<uint32_t> next;
      for (uint32_t u : seed)
        for (uint32_t i = start_[u]; i < start_[u + 1]; ++i) {
          if (focus[items_[i]]) continue;
          focus[items_[i]] = 1;
          for (uint32_t w : m_.hexes[items_[i]]) next.push_back(w);
        }
      std::sort(next.begin(), next.end());
      next.erase(std::unique(next.begin(), next.end()), next.end());
      seed.swap(next);
    }
    OptimiseStats ignored;
    optimise_worst_hexes(m_, domain_, iface_, tags_, surfaces_, OptimiseOptions{}, ignored, curves_, focus);
  }

  // A neighbour that may be carried along: not pinned, and not a feature vertex (the creases keep theirs).
  bool carried(uint32_t w) const { return !pinned_[w] && (tags_.empty() || tags_[w] == FeatureTag::Smooth); }

  // A group: vertices moved with v, each by weight * v's displacement.
  struct Group {
    std::vector<uint32_t> vertices;
    std::vector<double> weights;
  };

  // The carried vertices of the hexes around the vertices of `seed` (ascending, without v and the seed).
  std::vector<uint32_t> ring(uint32_t v, const std::vector<uint32_t>& seed, int region = -1) const {
    std::vector<uint32_t> out;
    for (uint32_t u : seed)
      for (uint32_t i = start_[u]; i < start_[u + 1]; ++i)
        if (region < 0 || m_.region[items_[i]] == region)
          for (uint32_t w : m_.hexes[items_[i]]) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    std::erase_if(out, [&](uint32_t w) {
      return w == v || !carried(w) || std::binary_search(seed.begin(), seed.end(), w);
    });
    return out;
  }

  // The groups tried with v, in order: each carried edge neighbour alone (ascending id); the carried vertices of
  // v's hexes of one region (per region, ascending); all of v's hexes (the star moves as a whole, only its rim
  // deforms); then 2 and 3 rings of hexes, ring k of n moving by 1 - k/n of v's displacement (the deformation
  // spread over several rims). A vertex whose nearest surface lies across a part thinner than a cell (a thin-part
  // snap) needs the part's vertices to move with it.
  std::vector<Group> groups(uint32_t v) const {
    std::vector<uint32_t> edge_neighbours, regions;
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
      const Hex& h = m_.hexes[items_[i]];
      regions.push_back(static_cast<uint32_t>(m_.region[items_[i]]));
      for (const auto& e : kHexEdges)
        if (h[e[0]] == v || h[e[1]] == v) edge_neighbours.push_back(h[e[0]] == v ? h[e[1]] : h[e[0]]);
    }
    std::sort(edge_neighbours.begin(), edge_neighbours.end());
    edge_neighbours.erase(std::unique(edge_neighbours.begin(), edge_neighbours.end()), edge_neighbours.end());
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    std::vector<Group> out;
    for (uint32_t w : edge_neighbours)
      if (carried(w)) out.push_back({{w}, {1.0}});
    const std::vector<uint32_t> self = {v};
    if (regions.size() > 1)
      for (uint32_t r : regions) {
        std::vector<uint32_t> part = ring(v, self, static_cast<int>(r));
        if (part.size() > 1) out.push_back({part, std::vector<double>(part.size(), 1.0)});
      }
    std::vector<uint32_t> star = ring(v, self);
    if (star.size() > 1) out.push_back({star, std::vector<double>(star.size(), 1.0)});
    // Soft groups: ring k of kRings moves by a weight falling linearly to the outermost ring's.
    std::vector<std::vector<uint32_t>> rings = {star};
    std::vector<uint32_t> seed = star;
    for (int k = 1; k < kRings; ++k) {
      seed.push_back(v);
      std::sort(seed.begin(), seed.end());
      seed.erase(std::unique(seed.begin(), seed.end()), seed.end());
      rings.push_back(ring(v, seed));
      seed.insert(seed.end(), rings.back().begin(), rings.back().end());
    }
    for (int n = 2; n <= kRings; ++n) {
      if (rings[n - 1].empty()) break;
      Group g;
      for (int k = 0; k < n; ++k)
        for (uint32_t w : rings[k]) {
          g.vertices.push_back(w);
          g.weights.push_back(1.0 - double(k) / n);
        }
      out.push_back(std::move(g));
    }
    return out;
  }

  struct GroupMove {
    std::vector<uint32_t> vertices;  // v first, then the group
    std::vector<double> weights;
    std::vector<Vec3> start;
    std::vector<double> limit;       // per vertex: the largest distance to its surface allowed after (v: none)
    MoveGate gate;                   // the hexes around any of them, ascending
  };

  // Each hex may drop to min(its value before, min_quality) (min_quality 0: validity only).
  GateRule rule() const { return GateRule{options_.min_quality > 0, options_.min_quality}; }

  // Moves v and one group, v by the largest fraction t of the way to one of its targets that brings it closer and
  // each group vertex by its weight times that, such that every hex around a moved vertex stays certified valid
  // with a scaled Jacobian of at least min(its value before, min_quality) (then also min with the mesh's minimum
  // before the fit), and every moved interface vertex of the group ends within max(tolerance, its distance
  // before) of its surface. Largest t first over all groups, then group order. 1 when it moved.
  int pull_group(uint32_t v) {
    const Vec3 start = m_.vertices[v];
    const double before = distance(v, start);
    if (!(before > tolerance_)) return 0;
    const std::vector<Group> candidates = groups(v);
    if (candidates.empty()) return 0;
    std::vector<GroupMove> moves;
    for (const Group& g : candidates) moves.push_back(prepare(v, g));
    for (int tier = 0; tier < 2; ++tier) {
      if (tier == 1) {
        if (!(options_.min_quality > 0)) break;
        for (GroupMove& mv : moves) mv.gate.relax(mesh_minimum_);
      }
      for (const Vec3& goal : targets(v)) {
        double t = 1;
        for (int k = 0; k <= kHalvings; ++k, t *= 0.5) {
          const Vec3 step = t * (goal - start);
          if (!(distance(v, start + step) < before)) continue;
          for (const GroupMove& mv : moves)
            if (try_group(mv, step)) {
              ++stats_.moves_group;
              return 1;
            }
        }
      }
    }
    return 0;
  }

  GroupMove prepare(uint32_t v, const Group& group) const {
    GroupMove mv{{}, {}, {}, {}, MoveGate(m_, rule())};
    std::vector<uint32_t> hexes;
    mv.vertices.push_back(v);
    mv.vertices.insert(mv.vertices.end(), group.vertices.begin(), group.vertices.end());
    mv.weights.push_back(1.0);
    mv.weights.insert(mv.weights.end(), group.weights.begin(), group.weights.end());
    for (uint32_t w : mv.vertices) {
      mv.start.push_back(m_.vertices[w]);
      const bool on_interface = iface_.vertex_object[w] >= 0;
      mv.limit.push_back(w == v || !on_interface ? INFINITY : std::max(tolerance_, distance(w, m_.vertices[w])));
      for (uint32_t i = start_[w]; i < start_[w + 1]; ++i) hexes.push_back(items_[i]);
    }
    std::sort(hexes.begin(), hexes.end());
    hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
    mv.gate.watch(std::move(hexes));
    return mv;
  }

  // Applies the displacement to the group's vertices; keeps it when admissible, else restores them.
  bool try_group(const GroupMove& mv, const Vec3& step) {
    bool ok = true;
    for (size_t i = 0; i < mv.vertices.size(); ++i) m_.vertices[mv.vertices[i]] = mv.start[i] + mv.weights[i] * step;
    for (size_t i = 1; i < mv.vertices.size() && ok; ++i)
      ok = !(distance(mv.vertices[i], m_.vertices[mv.vertices[i]]) > mv.limit[i]);
    ok = ok && mv.gate.passes();
    if (!ok)
      for (size_t i = 0; i < mv.vertices.size(); ++i) m_.vertices[mv.vertices[i]] = mv.start[i];
    else
      group_moved_.insert(group_moved_.end(), mv.vertices.begin(), mv.vertices.end());
    return ok;
  }

  HexMesh& m_;
  const Box3 domain_;
  const InterfaceSet& iface_;
  const std::vector<FeatureTag>& tags_;
  const std::vector<FeatureCurves>& curves_;
  const SurfaceIndex& surfaces_;
  const double tolerance_;
  const DistanceFitOptions& options_;
  DistanceFitStats& stats_;
  std::vector<uint32_t> start_, items_;  // CSR: the hexes around each vertex
  std::vector<char> pinned_;
  std::vector<uint32_t> group_moved_;  // the vertices group moves displaced since the last reoptimisation
  double mesh_minimum_ = 1;
  static constexpr int kHalvings = 6;  // fractions 1, 1/2, ..., 1/64
  static constexpr int kRings = 3;     // the widest soft group: three rings of hexes around v
};

}  // namespace

void fit_interface_distance(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                            const std::vector<FeatureTag>& tags, const std::vector<FeatureCurves>& curves,
                            const SurfaceIndex& surfaces, double tolerance, const DistanceFitOptions& options,
                            DistanceFitStats& stats) {
  if (options.passes <= 0) return;
  DistanceFit(mesh, domain, iface, tags, curves, surfaces, tolerance, options, stats).run();
}

}  // namespace hexref
