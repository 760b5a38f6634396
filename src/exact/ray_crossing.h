// Exact crossing of the +x ray from a symbolically perturbed point with a closed triangle (S26, S34).
//
// Arithmetic: exact (orient2d / orient3d signs and double comparisons only). The ray starts at
// p' = p + (eps^3, eps, eps^2) for an infinitesimal eps > 0, so it never meets an edge or a vertex and p'
// is never on a triangle's plane inside the triangle; parity over a closed surface then counts each
// crossing of the unperturbed ray exactly once, and a point on the surface gets the side of p'.
//
// Derivation (projection onto (y,z); q = (p_y + eps, p_z + eps^2)):
//   orient2d(u, v, q) = orient2d(u, v, p) + eps (u_z - v_z) + eps^2 (v_y - u_y),
// whose sign is the first nonzero of the three coefficients (nonzero when u != v in (y,z)).
// With n = (b-a)x(c-a):  n_x = orient2d_yz(a,b,c), n_y = orient2d_zx(a,b,c), n_z = orient2d_xy(a,b,c), and
//   orient3d(a,b,c,p') = n.(p'-a) = orient3d(a,b,c,p) + eps n_y + eps^2 n_z + eps^3 n_x.
// The ray p' + t e_x meets the plane at t = -n.(p'-a) / n_x, so the hit is at larger x iff
// sign(n.(p'-a)) = -sign(n_x). A triangle whose (y,z) projection is degenerate (n_x = 0) is never crossed.
// Complexity: O(1): at most 4 orient2d, 1 orient3d and 3 more orient2d for the normal's components.
#pragma once
#include "core/vec3.h"

namespace hexref::exact {

bool perturbed_ray_crosses_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace hexref::exact
