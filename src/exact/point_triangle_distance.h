// Distance from a point to a closed triangle (S7(3), S34).
//
// compare_squared_distance: EXACT sign of dist^2(p, T) - w^2. dist^2 is the minimum over the pieces of T
// whose closest point to p lies in the piece (3 vertices; the 3 open edges whose line projection of p falls
// strictly inside; the open face when the plane projection of p falls strictly inside). Since subtracting
// w^2 is monotone, sign(min - w^2) = min of the pieces' signs. Every validity test and every piece value is a
// polynomial of degree <= 6 in the inputs, evaluated with a certified double filter (FilteredNumber) and, only
// when that cannot decide, with GMP rationals. Degenerate triangles are handled (the face piece is never valid).
// Complexity: O(1); about 300 flops when the filter decides.
//
// squared_distance: floating point (plane projection when inside, else nearest edge point), for
// measurements and for pruning with a margin; never for decisions.
#pragma once
#include "core/sign.h"
#include "core/vec3.h"

namespace hexref::exact {

// Sign of dist^2(p, triangle abc) - w^2, exact for the given doubles (w is used through w^2, so its sign is
// irrelevant).
Sign compare_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double w);

// Floating-point squared distance and closest point (robust for degenerate triangles). Both are evaluated on
// the corners in lexicographic order, so they give the same bits for any order of a, b, c (a rotated or
// reversed triangle included: spec/input.md, Orientation independence).
double squared_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
Vec3 closest_point(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
// Floating-point closest point of the segment [a, b] (a when the segment is degenerate).
Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

// Number of compare_squared_distance quantities that needed GMP, on the calling thread (for tests/reports).
long long distance_exact_evaluations();

}  // namespace hexref::exact
