// Exact overlap of a closed triangle and a closed axis-aligned box (S23, S29).
//
// Arithmetic: exact. The separating-axis theorem with the 13 candidate axes (3 box normals, the triangle
// normal, the 9 products e_i x edge) is decided with exact signs only: box normals by double comparisons,
// the triangle normal by orient3d at the two extreme box corners, the edge axes by 2x2 determinants of
// coordinate differences (double filter with Shewchuk's orient2d bound, then a zero column or an error-free
// check, exact/error_free.h, then GMP). Zero-length axes
// never separate, so degenerate triangles and flat boxes (lo == hi in some coordinate) are handled too.
// Complexity: O(1), about 20 filtered 2x2/3x3 determinants in the worst case.
//
// The result is a bool, not a Sign: touching (sharing only boundary points) counts as overlap, so there is
// no third "on" answer to report. A box with lo > hi in some coordinate is empty and meets nothing.
#pragma once
#include "core/vec3.h"

namespace hexref::exact {

bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Box3& box);

}  // namespace hexref::exact
