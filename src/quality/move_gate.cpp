#include "quality/move_gate.h"

#include <algorithm>

#include "exact/hex_validity.h"

namespace hexref {

bool hex_valid(const HexPoints& x) { return exact::hex_certified_valid(x); }

bool hex_valid(const std::vector<Vec3>& vertices, const Hex& h) {
  HexPoints x;
  for (int k = 0; k < 8; ++k) x[k] = vertices[h[k]];
  return hex_valid(x);
}

// The floating bounds first, the certificate last: a smoothing step leaves many hexes badly bent, and the bounds
// refuse them before the certificate has to subdivide them (measured: certifying first, the armadillo's smoothing
// stage took 25 s against 6.4 s with the corner gate). A hex refused by a bound is Invalid when a corner is not
// positive (exact), as if the corners had been tested first; the certificate's own first step is that corner test.
GateVerdict judge_hex(const HexPoints& x, const HexLimits& limits, double* scaled) {
  auto refused = [&](GateVerdict why) { return corners_positive_exact(x) ? why : GateVerdict::Invalid; };
  if (limits.min_scaled_jacobian > -INFINITY) {
    const double q = scaled_jacobian(x);
    if (scaled) *scaled = q;
    if (!(q >= limits.min_scaled_jacobian)) return refused(GateVerdict::LowQuality);  // NaN is refused too
  }
  if (limits.max_condition < INFINITY && condition_number(x) > limits.max_condition)
    return refused(GateVerdict::BadShape);
  if (limits.max_edge_ratio < INFINITY && edge_ratio(x) > limits.max_edge_ratio) return refused(GateVerdict::BadShape);
  return hex_valid(x) ? GateVerdict::Pass : GateVerdict::Invalid;
}

HexLimits GateRule::limits(double before) const {
  HexLimits l;
  if (quality) l.min_scaled_jacobian = std::min(before, floor);
  return l;
}

HexLimits GateRule::limits(const HexPoints& before) const {
  HexLimits l = limits(quality ? scaled_jacobian(before) : 0.0);
  if (condition_cap > 0) l.max_condition = std::max(condition_number(before), condition_cap);
  if (edge_ratio_cap > 0) l.max_edge_ratio = std::max(edge_ratio(before), edge_ratio_cap);
  return l;
}

void MoveGate::watch(std::vector<uint32_t> hexes) {
  hexes_ = std::move(hexes);
  limits_.clear();
  limits_.reserve(hexes_.size());
  for (uint32_t e : hexes_) limits_.push_back(rule_.limits(hex_points(*mesh_, e)));
}

void MoveGate::relax(double floor) {
  if (!rule_.quality) return;
  for (HexLimits& l : limits_) l.min_scaled_jacobian = std::min(l.min_scaled_jacobian, floor);
}

GateVerdict MoveGate::verdict() const {
  for (size_t i = 0; i < hexes_.size(); ++i)
    if (const GateVerdict v = judge_hex(hex_points(*mesh_, hexes_[i]), limits_[i]); v != GateVerdict::Pass) return v;
  return GateVerdict::Pass;
}

std::vector<uint32_t> MoveGate::failing() const {
  std::vector<uint32_t> out;
  for (size_t i = 0; i < hexes_.size(); ++i)
    if (judge_hex(hex_points(*mesh_, hexes_[i]), limits_[i]) != GateVerdict::Pass) out.push_back(hexes_[i]);
  return out;
}

}  // namespace hexref
