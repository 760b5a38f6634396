// Paper step S27 (section 3.3 "Tolerance"): the user tolerance is rounded to a power of two relative to the
// domain's longest side, and its exponent gives the number of subdivision levels.
//
// Arithmetic: doubles; powers of two and their comparisons are exact.
#pragma once

namespace hexref {

enum class ToleranceRounding { Linear, Log, Floor };

struct RoundedTolerance {
  double requested = 0;       // model units, as given (or derived from --levels)
  double rounded = 0;         // model units: longest_side * 2^-levels
  double relative = 0;        // rounded / longest_side = 2^-levels
  int levels = 0;             // number of subdivision levels (element edge at the surface is `rounded`)
};

// tau_r = 2^e with e the integer nearest to the relative tolerance in the chosen sense:
// Linear: argmin_k |t - 2^k|, ties to the smaller (finer) power; Log: nearest in log2, ties finer;
// Floor: the largest power not above t. levels = -e, clamped to [1, max_levels].
RoundedTolerance round_tolerance(double tolerance, double longest_side, ToleranceRounding mode, int max_levels);
RoundedTolerance tolerance_from_levels(int levels, double longest_side);
const char* rounding_name(ToleranceRounding mode);  // "linear" | "log" | "floor"

}  // namespace hexref
