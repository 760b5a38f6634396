// Error-free shortcuts for 2x2 determinants of differences, used between the static filter and the GMP
// fallback. When the four differences and the two products are all exact in double (checked with Knuth's
// TwoSum tail and an fma residual), the doubles `left` and `right` equal the real values, so comparing them
// gives the exact sign. Typical for lattice-aligned data (dyadic coordinates with short mantissas), where the
// determinant is often exactly zero and the filter cannot certify it.
// Arithmetic: IEEE double with round-to-nearest; std::fma rounds once. Underflow is refused (a residual could
// round to zero), so the answer is the exact sign whenever it returns true.
#pragma once
#include <cmath>

#include "core/sign.h"

namespace hexref::exact {

// d = a - b, true when it is exact and finite.
inline bool exact_difference(double a, double b, double& d) {
  d = a - b;
  if (!std::isfinite(d)) return false;
  const double bb = d - a;  // TwoSum of a and -b: tail = (a - (d - bb)) + (-b - bb)
  return (a - (d - bb)) + (-b - bb) == 0;
}

// p = x * y, true when it is exact, finite and not in the underflow range.
inline bool exact_product(double x, double y, double& p) {
  p = x * y;
  if (p == 0) return x == 0 || y == 0;
  if (!std::isfinite(p) || std::fabs(p) < 0x1p-900) return false;
  return std::fma(x, y, -p) == 0;
}

// Sign of (a0 - a1)(b0 - b1) - (c0 - c1)(d0 - d1) when every step is exact; false when it cannot tell.
inline bool exact_det2_of_differences(double a0, double a1, double b0, double b1, double c0, double c1, double d0,
                                      double d1, Sign& out) {
  double a, b, c, d, left, right;
  if (!exact_difference(a0, a1, a) || !exact_difference(b0, b1, b) || !exact_difference(c0, c1, c) ||
      !exact_difference(d0, d1, d) || !exact_product(a, b, left) || !exact_product(c, d, right))
    return false;
  out = left > right ? Sign::Positive : left < right ? Sign::Negative : Sign::Zero;
  return true;
}

}  // namespace hexref::exact
