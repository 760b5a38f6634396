// Projection of a point onto the closest point of one object's surface (paper S52), shared by the smoothing and
// the local optimisation so that both put interface vertices at the same place.
// Arithmetic: the nearest triangle by the octree's floating distance; the closest point in floating point on the
// triangle's canonical corners, so the result does not depend on triangle numbering.
#pragma once
#include "core/vec3.h"
#include "octree/surface_index.h"

namespace hexref {

Vec3 project_onto_surface(const SurfaceIndex& surfaces, int object, const Vec3& p);

}  // namespace hexref
