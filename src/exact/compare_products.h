// Exact comparison of two products' magnitudes, |a*b| against |c*d|, for doubles: the asymptotic face decider of the
// boundary cells (subdivide/boundary_cell.cpp) and of the level-set contour compares the saddle's two diagonals so.
//
// Arithmetic: the products in double precision first, each within half an ulp (relative 2^-53) of the exact one; a
// gap above 2^-50 of the larger product (4 ulps) cannot be rounding, so its sign is certain. Overflow, the subnormal
// range (products below 2^-900) and closer gaps fall back to GMP rationals (every double is a rational, so the
// fallback is exact). The answer is the sign of |a*b| - |c*d| of the given doubles, always.
#pragma once
#include "core/sign.h"

namespace hexref::exact {

Sign compare_abs_products(double a, double b, double c, double d);

}  // namespace hexref::exact
