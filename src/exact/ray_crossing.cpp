#include "exact/ray_crossing.h"

#include "exact/predicates.h"

namespace hexref::exact {
namespace {

// Sign of orient2d((u_y,u_z), (v_y,v_z), q) for the perturbed q (see header).
Sign perturbed_orient_yz(const Vec3& u, const Vec3& v, const Vec3& p) {
  const Sign s = orient2d(u.y, u.z, v.y, v.z, p.y, p.z);
  if (s != Sign::Zero) return s;
  if (u.z != v.z) return u.z > v.z ? Sign::Positive : Sign::Negative;
  if (v.y != u.y) return v.y > u.y ? Sign::Positive : Sign::Negative;
  return Sign::Zero;  // u == v in (y,z): only possible for a degenerate projection, excluded by the caller
}

}  // namespace

bool perturbed_ray_crosses_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Sign nx = orient2d(a.y, a.z, b.y, b.z, c.y, c.z);
  if (nx == Sign::Zero) return false;
  if (perturbed_orient_yz(a, b, p) != nx) return false;
  if (perturbed_orient_yz(b, c, p) != nx) return false;
  if (perturbed_orient_yz(c, a, p) != nx) return false;
  Sign side = orient3d(a, b, c, p);
  if (side == Sign::Zero) side = orient2d_projected(a, b, c, 2, 0);  // n_y
  if (side == Sign::Zero) side = orient2d_projected(a, b, c, 0, 1);  // n_z
  if (side == Sign::Zero) side = nx;                                 // n_x
  return side == -nx;
}

}  // namespace hexref::exact
