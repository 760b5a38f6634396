#include "subdivide/tolerance.h"

#include <cmath>

#include "core/error.h"

namespace hexref {

RoundedTolerance round_tolerance(double tolerance, double longest_side, ToleranceRounding mode, int max_levels) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Error(ErrorKind::BadOption, "--tolerance must be a positive finite number");
  const double t = tolerance / longest_side;
  // Smallest e with 2^e >= t is ceil(log2 t); compare against its neighbours exactly (powers of two).
  int lo = static_cast<int>(std::floor(std::log2(t)));
  while (std::ldexp(1.0, lo) > t) --lo;
  while (std::ldexp(1.0, lo + 1) <= t) ++lo;
  const double p_lo = std::ldexp(1.0, lo), p_hi = std::ldexp(1.0, lo + 1);
  int e = lo;
  if (t != p_lo) {
    switch (mode) {
      case ToleranceRounding::Linear: e = (p_hi - t < t - p_lo) ? lo + 1 : lo; break;
      case ToleranceRounding::Log: e = (std::log2(t) - lo > 0.5) ? lo + 1 : lo; break;
      case ToleranceRounding::Floor: e = lo; break;
    }
  }
  int levels = -e;
  if (levels < 1) levels = 1;
  if (levels > max_levels)
    throw Error(ErrorKind::BadOption, "--tolerance " + std::to_string(tolerance) + " needs " + std::to_string(levels) +
                                          " levels; at most " + std::to_string(max_levels) + " are supported");
  RoundedTolerance r = tolerance_from_levels(levels, longest_side);
  r.requested = tolerance;
  return r;
}

RoundedTolerance tolerance_from_levels(int levels, double longest_side) {
  RoundedTolerance r;
  r.levels = levels;
  r.relative = std::ldexp(1.0, -levels);
  r.rounded = longest_side * r.relative;
  r.requested = r.rounded;
  return r;
}

const char* rounding_name(ToleranceRounding mode) {
  switch (mode) {
    case ToleranceRounding::Linear: return "linear";
    case ToleranceRounding::Log: return "log";
    case ToleranceRounding::Floor: return "floor";
  }
  return "linear";
}

}  // namespace hexref
