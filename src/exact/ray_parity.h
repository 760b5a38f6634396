// Exact point-in-closed-surface test by ray parity with symbolic perturbation (Simulation of Simplicity).
//
// Arithmetic: signs of exact orient2d/orient3d determinants of the input doubles and exact double
// comparisons; no constructions. The query point p is perturbed to q = p + (e^3, e, e^2) for an
// infinitesimal e > 0 and the ray q + t(1,0,0), t > 0, is tested against every triangle:
//  - in the (y,z) plane, orient2d(a, b, q) = orient2d(a, b, p) + e (a_z - b_z) + e^2 (b_y - a_y); its sign
//    is the first nonzero of the three terms (all three vanish only when a, b coincide in (y,z));
//  - orient3d(a, b, c, q) = n.(p - a) + e n_y + e^2 n_z + e^3 n_x with n = (b-a)x(c-a), and
//    n_x = orient2d_yz(a,b,c), n_y = orient2d_zx(a,b,c), n_z = orient2d_xy(a,b,c);
//  - the ray meets the plane at t* = -n.(q-a) / n_x, so the crossing is at larger x iff
//    sign orient3d(a,b,c,q) = -sign n_x.
// A triangle whose (y,z) projection is degenerate (n_x = 0) is never crossed: the perturbed ray misses it.
// Since q is never on any projected edge, the crossing count has the parity of q's true position, which
// equals p's whenever p is not on the surface; for p on the surface the answer is the (deterministic)
// position of q. Triangle orientation and order do not matter.
#pragma once
#include "core/sign.h"
#include "core/surface.h"
#include "core/vec3.h"

namespace hexref::exact {

// Whether the ray from the perturbed p in direction +x crosses triangle (a, b, c).
bool perturbed_ray_crosses(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);

// Negative when p (perturbed) is inside the closed surface, Positive when outside; never Zero.
// Brute force over all triangles: O(n). Precondition: the surface is closed (every edge used an even
// number of times), otherwise parity has no meaning.
Sign side_of_closed_surface(const SurfaceMesh& mesh, const Vec3& p);

}  // namespace hexref::exact
