// The one move gate: decides whether hexes changed by a vertex move (or newly made) are acceptable. Every stage
// that moves vertices or makes hexes asks it (centroid smoothing, its corner snaps and hanging-node reset, the
// distance fit's single and group moves, the crease fit, the local optimisation, feature capture, boundary
// merging, the scaffold's block shaping, the final split's centre choice, tet2hex's output check); the stages
// differ only in the rule.
//
// A hex passes when
//   1. it is certified valid: det J > 0 on the whole closed parameter cube (exact::hex_certified_valid). All 8
//      corner determinants positive is not enough: det J is triquadratic and can be negative between positive
//      corners (spec/invariants.md, I-JAC);
//   2. its scaled Jacobian is >= limits.min_scaled_jacobian (floating; -inf: no bound);
//   3. its condition number is <= limits.max_condition and its edge ratio <= limits.max_edge_ratio (floating).
// Evaluated cheapest first: the floating bounds (LowQuality, BadShape; Invalid instead when a corner is not
// positive, exact), the certificate last (Invalid).
// The limits come from the hex's state before the move and the caller's GateRule:
//   min scaled Jacobian = min(before, floor)        when rule.quality (else none);
//   max condition       = max(before, condition_cap) when condition_cap > 0 (else none); edge ratio likewise.
// A caller with a second tier (accept down to the mesh's minimum when nothing passes) lowers the bounds with
// MoveGate::relax.
//
// Arithmetic: validity exact (exact/hex_validity.h); the quality bounds floating, as before. Deterministic: the
// verdict depends only on the hex's coordinates and its limits.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "quality/jacobian.h"

namespace hexref {

// What one hex may end with.
struct HexLimits {
  double min_scaled_jacobian = -INFINITY;  // -inf: validity only
  double max_condition = INFINITY;
  double max_edge_ratio = INFINITY;
};

enum class GateVerdict : uint8_t { Pass, Invalid, LowQuality, BadShape };

// The one validity predicate of the mesher: det J > 0 on the whole hex (exact).
bool hex_valid(const HexPoints& x);
bool hex_valid(const std::vector<Vec3>& vertices, const Hex& h);

// The gate on one hex. *scaled receives the hex's scaled Jacobian when it was computed (with a finite quality
// bound, whatever the verdict); it is left alone otherwise.
GateVerdict judge_hex(const HexPoints& x, const HexLimits& limits, double* scaled = nullptr);
inline bool hex_passes(const HexPoints& x, const HexLimits& limits) {
  return judge_hex(x, limits) == GateVerdict::Pass;
}

// A caller's rule (see the header comment).
struct GateRule {
  bool quality = false;       // bound the scaled Jacobian by min(before, floor); false: validity only
  double floor = 0;
  double condition_cap = 0;   // > 0: condition <= max(before, condition_cap)
  double edge_ratio_cap = 0;  // > 0: edge ratio <= max(before, edge_ratio_cap)

  // The limits of a hex whose scaled Jacobian before is `before` (no shape caps: for callers without them).
  HexLimits limits(double before) const;
  // The limits of a hex from its points before the move (the shape caps only when set).
  HexLimits limits(const HexPoints& before) const;
};

// The gate over a set of mesh hexes around a move: watch() records each hex's limits from the current positions;
// after the caller has moved vertices, passes() / failing() judge them at the new positions.
class MoveGate {
 public:
  MoveGate(const HexMesh& mesh, const GateRule& rule) : mesh_(&mesh), rule_(rule) {}

  // The hexes the move may change (judged in this order); their limits from the positions now.
  void watch(std::vector<uint32_t> hexes);
  template <class It>
  void watch(It begin, It end) { watch(std::vector<uint32_t>(begin, end)); }
  bool watching() const { return !hexes_.empty(); }
  // Lowers every scaled-Jacobian bound to at most `floor` (a caller's second tier); only with rule.quality.
  void relax(double floor);

  // The first watched hex that fails at the current positions (its verdict), or Pass.
  GateVerdict verdict() const;
  bool passes() const { return verdict() == GateVerdict::Pass; }
  // Every watched hex that fails at the current positions, in watch order.
  std::vector<uint32_t> failing() const;

  const std::vector<uint32_t>& hexes() const { return hexes_; }
  const std::vector<HexLimits>& limits() const { return limits_; }

 private:
  const HexMesh* mesh_;
  GateRule rule_;
  std::vector<uint32_t> hexes_;
  std::vector<HexLimits> limits_;
};

}  // namespace hexref
