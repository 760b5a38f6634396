// Exact geometric predicates on double inputs.
//
// Arithmetic: each predicate is evaluated first in double precision with a forward error bound
// (Shewchuk's static bounds, "A" stage); when the result cannot be certified, orient2d first answers
// Zero for two equal points, then tries an error-free check (exact/error_free.h: every difference and
// product exact, then compare), and otherwise
// the determinant is recomputed exactly with GMP rationals (every double is a rational, so the fallback is exact). The answer is the sign of
// the exact determinant of the given doubles, always.
#pragma once
#include "core/sign.h"
#include "core/vec3.h"

namespace hexref::exact {

// Sign of det[b-a, c-a] in the plane of coordinates (i, j) of the points (i, j in {0,1,2}, i != j).
// Positive when a, b, c turn counter-clockwise.
Sign orient2d(double ax, double ay, double bx, double by, double cx, double cy);
Sign orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j);

// Sign of det[b-a, c-a, d-a]. Positive for a=(0,0,0), b=(1,0,0), c=(0,1,0), d=(0,0,1):
// d lies on the side of plane (a,b,c) towards which the normal (b-a)x(c-a) points.
Sign orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Counts of how often the double filter failed and the exact path ran (for reports and tests).
struct PredicateCounters {
  long long orient2d_exact = 0;
  long long orient3d_exact = 0;
};
PredicateCounters predicate_counters();  // thread-local counters of the calling thread

}  // namespace hexref::exact
