#include "smooth/surface_projection.h"

#include "exact/point_triangle_distance.h"
#include "octree/triangle_octree.h"

namespace hexref {

Vec3 project_onto_surface(const SurfaceIndex& surfaces, int object, const Vec3& p) {
  if (object < 0) return p;
  const TriangleOctree& tree = surfaces.octree(object);
  const NearestResult r = tree.nearest(p);
  if (r.triangle == UINT32_MAX) return p;
  const std::array<Vec3, 3> c = tree.canonical_corners(r.triangle);
  return exact::closest_point(p, c[0], c[1], c[2]);
}

}  // namespace hexref
