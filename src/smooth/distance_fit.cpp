#include "smooth/distance_fit.h"

#include <algorithm>
#include <cmath>

#include "quality/jacobian.h"
#include "smooth/csr.h"
#include "smooth/pinned_vertices.h"
#include "smooth/surface_projection.h"

namespace hexref {

namespace {

class DistanceFit {
 public:
  DistanceFit(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
              const std::vector<FeatureCurves>& curves, const SurfaceIndex& surfaces, double tolerance,
              const DistanceFitOptions& options, DistanceFitStats& stats)
      : m_(mesh), iface_(iface), tags_(tags), curves_(curves), surfaces_(surfaces), tolerance_(tolerance),
        options_(options), stats_(stats) {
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
    std::vector<double> bound;
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i)
      bound.push_back(std::min(scaled_jacobian(hex_points(m_, items_[i])), options_.min_quality));
    for (int tier = 0; tier < 2; ++tier) {
      if (tier == 1) {
        if (!(options_.min_quality > 0)) break;
        for (double& b : bound) b = std::min(b, mesh_minimum_);
      }
      for (const Vec3& goal : targets(v)) {
        double t = 1;
        for (int k = 0; k <= kHalvings; ++k, t *= 0.5) {
          const Vec3 p = start + t * (goal - start);
          if (!(distance(v, p) < before)) continue;
          m_.vertices[v] = p;
          if (admissible(v, bound)) {
            ++(k == 0 ? stats_.moves_full : stats_.moves_partial);
            return 1;
          }
        }
      }
    }
    m_.vertices[v] = start;
    return 0;
  }

  bool admissible(uint32_t v, const std::vector<double>& bound) const {
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
      const HexPoints x = hex_points(m_, items_[i]);
      if (!corners_positive_exact(x)) return false;
      if (options_.min_quality > 0 && scaled_jacobian(x) < bound[i - start_[v]]) return false;
    }
    return true;
  }

  HexMesh& m_;
  const InterfaceSet& iface_;
  const std::vector<FeatureTag>& tags_;
  const std::vector<FeatureCurves>& curves_;
  const SurfaceIndex& surfaces_;
  const double tolerance_;
  const DistanceFitOptions& options_;
  DistanceFitStats& stats_;
  std::vector<uint32_t> start_, items_;  // CSR: the hexes around each vertex
  std::vector<char> pinned_;
  double mesh_minimum_ = 1;
  static constexpr int kHalvings = 6;  // fractions 1, 1/2, ..., 1/64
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
