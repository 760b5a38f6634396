// The sharp features of the input surfaces (S42-S45, S49): edges whose two triangles' unit normals satisfy
// n1.n2 < cos_sharp (the same threshold as the per-vertex sharpness check), and feature corners, the vertices
// where the number of sharp edges is not 2 (three or more creases meet, or a crease ends).
//
// Used by the crease rule (a crease vertex is projected onto the nearest feature segment instead of the nearest
// surface point, so that smoothing keeps the creases where the input has them), by the corner rule (a corner-tagged
// mesh vertex is moved onto its input corner) and by the test that measures how far the mesh's feature edges are
// from the input's.
//
// Arithmetic: normals and distances in floating point (constructions; the decisions that matter, hex positivity,
// are made exactly by the smoothing gate). Queries use a uniform hash grid of the segments (cell = the query
// radius), so a query costs O(segments near p). Deterministic: ties broken by segment index, which follows the
// canonical (sorted vertex id) edge order.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

struct EdgeTable;

struct FeatureSegment {
  Vec3 a, b;
};

class FeatureCurves {
 public:
  // radius: the largest distance a query looks (the pipeline: 2 tau_r).
  FeatureCurves(const SurfaceMesh& surface, double cos_sharp, double radius);

  const std::vector<FeatureSegment>& segments() const { return segments_; }
  // The creases as polylines between corners (a closed crease: first point == last point), in a canonical order.
  const std::vector<std::vector<Vec3>>& chains() const { return chains_; }
  const std::vector<Vec3>& corners() const { return corners_; }
  // The closest point of the nearest segment within the radius of p; false when there is none.
  bool nearest_point(const Vec3& p, Vec3& out) const;
  // The index in corners() of the nearest corner within the radius of p; -1 when there is none.
  int64_t nearest_corner(const Vec3& p) const;

 private:
  void build_chains(const SurfaceMesh& surface, const EdgeTable& edges, double cos_sharp,
                    const std::vector<int>& sharp_degree);
  int64_t cell_key(int64_t i, int64_t j, int64_t k) const;
  template <class Distance2>
  uint32_t nearest_filed(const std::unordered_map<int64_t, std::vector<uint32_t>>& cells, const Vec3& p,
                         Distance2 distance2) const;
  std::array<int64_t, 3> cell_of(const Vec3& p) const;

  std::vector<FeatureSegment> segments_;
  std::vector<Vec3> corners_;
  std::vector<std::vector<Vec3>> chains_;
  double radius_;
  std::unordered_map<int64_t, std::vector<uint32_t>> segment_cells_, corner_cells_;
};


}  // namespace hexref
