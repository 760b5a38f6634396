#include "exact/ray_parity.h"

#include "exact/ray_crossing.h"

namespace hexref::exact {

Sign side_of_closed_surface(const SurfaceMesh& mesh, const Vec3& p) {
  bool inside = false;
  for (const Tri& t : mesh.triangles)
    if (perturbed_ray_crosses_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) inside = !inside;
  return inside ? Sign::Negative : Sign::Positive;
}

}  // namespace hexref::exact
