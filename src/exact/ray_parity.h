// Exact point-in-closed-surface test by ray parity with symbolic perturbation, brute force over all triangles
// (validation's nesting depths; the octree's accelerated side() uses the same crossing predicate).
//
// Arithmetic: exact, through exact/ray_crossing.h (the derivation of the perturbation is written there). The
// query point is p + (e^3, e, e^2): no ray meets an edge or a vertex, and a point on the surface gets the side
// of its perturbation. Triangle orientation and order do not matter.
#pragma once
#include "core/sign.h"
#include "core/surface.h"
#include "core/vec3.h"

namespace hexref::exact {

// Negative when p (perturbed) is inside the closed surface, Positive when outside; never Zero. O(n).
// Precondition: the surface is closed (every edge used an even number of times).
Sign side_of_closed_surface(const SurfaceMesh& mesh, const Vec3& p);

}  // namespace hexref::exact
