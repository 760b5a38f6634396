// FilteredNumber: a double together with a certified bound on its absolute error, for evaluating small
// polynomials of double inputs as a filter in front of an exact (GMP) evaluation.
//
// Arithmetic: every operation rounds once; the bound adds 2^-52·|result| (at least one half-ulp of the
// exact result, with room for the rounding of the bound itself) plus 2^-1060 (covers an underflowed
// result), and propagates the operands' bounds with the usual first-order-plus-product terms. A sign is
// certified only when |value| exceeds the bound by a relative 2^-40 (absorbs the rounding of the bound's
// own computation, which is a few dozen operations at most). Overflow gives inf/NaN, which never certifies.
// Internal header of src/exact.
#pragma once
#include <cmath>

#include "core/sign.h"

namespace hexref::exact {

struct FilteredNumber {
  double v = 0;  // computed value
  double e = 0;  // bound on |v - exact value|
};

namespace filtered_detail {
inline constexpr double kRound = 0x1p-52;
inline constexpr double kUnderflow = 0x1p-1060;
}  // namespace filtered_detail

inline FilteredNumber operator+(FilteredNumber a, FilteredNumber b) {
  const double v = a.v + b.v;
  return {v, a.e + b.e + filtered_detail::kRound * std::fabs(v) + filtered_detail::kUnderflow};
}
inline FilteredNumber operator-(FilteredNumber a, FilteredNumber b) {
  const double v = a.v - b.v;
  return {v, a.e + b.e + filtered_detail::kRound * std::fabs(v) + filtered_detail::kUnderflow};
}
inline FilteredNumber operator*(FilteredNumber a, FilteredNumber b) {
  const double v = a.v * b.v;
  return {v, std::fabs(a.v) * b.e + std::fabs(b.v) * a.e + a.e * b.e + filtered_detail::kRound * std::fabs(v) +
                 filtered_detail::kUnderflow};
}

// Writes the certified sign and returns true, or returns false when the filter cannot decide.
inline bool certified_sign(FilteredNumber x, Sign& out) {
  const double bound = x.e * (1 + 0x1p-40);
  if (x.v > bound) { out = Sign::Positive; return true; }
  if (-x.v > bound) { out = Sign::Negative; return true; }
  return false;
}

}  // namespace hexref::exact
