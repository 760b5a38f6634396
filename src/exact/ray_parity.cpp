#include "exact/ray_parity.h"

#include "exact/predicates.h"

namespace hexref::exact {
namespace {

Sign compare(double u, double v) { return u < v ? Sign::Negative : (u > v ? Sign::Positive : Sign::Zero); }

// Sign of orient2d(a, b, q) in the (y,z) plane for q = (p_y + e, p_z + e^2).
Sign perturbed_side_yz(const Vec3& a, const Vec3& b, const Vec3& p) {
  Sign s = orient2d(a.y, a.z, b.y, b.z, p.y, p.z);
  if (s != Sign::Zero) return s;
  s = compare(a.z, b.z);  // coefficient of e: a_z - b_z
  if (s != Sign::Zero) return s;
  return compare(b.y, a.y);  // coefficient of e^2: b_y - a_y
}

}  // namespace

bool perturbed_ray_crosses(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Sign nx = orient2d_projected(a, b, c, 1, 2);
  if (nx == Sign::Zero) return false;
  // Strictly inside the projected triangle: q is on the same side of all three edges as the triangle.
  if (perturbed_side_yz(a, b, p) != nx || perturbed_side_yz(b, c, p) != nx || perturbed_side_yz(c, a, p) != nx)
    return false;
  Sign above = orient3d(a, b, c, p);
  if (above == Sign::Zero) above = orient2d_projected(a, b, c, 2, 0);  // e:   n_y
  if (above == Sign::Zero) above = orient2d_projected(a, b, c, 0, 1);  // e^2: n_z
  if (above == Sign::Zero) above = nx;                                 // e^3: n_x
  return above == -nx;
}

Sign side_of_closed_surface(const SurfaceMesh& mesh, const Vec3& p) {
  bool inside = false;
  for (const Tri& t : mesh.triangles)
    if (perturbed_ray_crosses(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], p)) inside = !inside;
  return inside ? Sign::Negative : Sign::Positive;
}

}  // namespace hexref::exact
