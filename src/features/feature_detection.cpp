#include "features/feature_detection.h"

#include <algorithm>

#include "core/parallel.h"

#include <cmath>

#include "octree/triangle_octree.h"

namespace hexref {

FeatureTag classify_normals(const std::vector<Vec3>& n, const FeatureOptions& options) {
  double theta = 2;
  size_t a = 0, b = 0;
  for (size_t i = 0; i < n.size(); ++i)
    for (size_t j = i + 1; j < n.size(); ++j) {
      const double d = dot(n[i], n[j]);
      if (d < theta) theta = d, a = i, b = j;
    }
  if (!(theta < options.cos_sharp)) return FeatureTag::Smooth;
  const Vec3 c = cross(n[a], n[b]);
  const double l = norm(c);
  // Opposite normals (a thin sheet) have no crease direction: call it a corner, which keeps the vertex fixed.
  if (!(l > 1e-12)) return FeatureTag::Corner;
  const Vec3 axis = (1.0 / l) * c;
  double phi = 0;
  for (const Vec3& m : n) phi = std::max(phi, std::fabs(dot(m, axis)));
  return phi > options.cos_corner ? FeatureTag::Corner : FeatureTag::Edge;
}

std::vector<FeatureTag> detect_features(const HexMesh& mesh, const InterfaceSet& iface, const SurfaceIndex& surfaces,
                                        double radius, const FeatureOptions& options, FeatureStats& stats) {
  std::vector<FeatureTag> tags(mesh.vertices.size(), FeatureTag::Smooth);
  if (!options.enabled) return tags;
  parallel_for(size_t(0), mesh.vertices.size(), [&](size_t v) {
    const int k = iface.vertex_object[v];
    if (k < 0) return;
    const TriangleOctree& tree = surfaces.octree(k);
    const Vec3 p = mesh.vertices[v];
    const Vec3 r{radius, radius, radius};
    std::vector<uint32_t> tris = tree.triangles_meeting_box(Box3{p - r, p + r});
    // Canonical order and corners: the samples must not depend on triangle numbering.
    std::sort(tris.begin(), tris.end(), [&](uint32_t a, uint32_t b) { return tree.canonical_less(a, b); });
    const size_t step = tris.size() > kMaxFeatureSamples ? (tris.size() + kMaxFeatureSamples - 1) / kMaxFeatureSamples : 1;
    std::vector<Vec3> normals;
    for (size_t i = 0; i < tris.size(); i += step) {
      const std::array<Vec3, 3> t = tree.canonical_corners(tris[i]);
      const Vec3 c = cross(t[1] - t[0], t[2] - t[0]);
      const double l = norm(c);
      if (l > 0) normals.push_back((1.0 / l) * c);
    }
    tags[v] = classify_normals(normals, options);
  });
  for (size_t v = 0; v < tags.size(); ++v) {
    if (iface.vertex_object[v] >= 0) ++stats.vertices_sampled;
    stats.edge_vertices += tags[v] == FeatureTag::Edge;
    stats.corner_vertices += tags[v] == FeatureTag::Corner;
  }
  return tags;
}

}  // namespace hexref
