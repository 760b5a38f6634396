// Hex quality metrics (paper S53-S55), Verdict-compatible definitions in VTK node order (core/hex_mesh.h).
//
// Corner Jacobian of corner c: J_c = [x_a - x_c, x_b - x_c, x_d - x_c] with (a, b, d) = kCornerNeighbours[c].
// Centre Jacobian (Verdict's 9th sample): the principal axes
//   X1 = (x1-x0)+(x2-x3)+(x5-x4)+(x6-x7), X2 = (x3-x0)+(x2-x1)+(x7-x4)+(x6-x5), X3 = (x4-x0)+(x5-x1)+(x6-x2)+(x7-x3),
// i.e. 4 times the derivatives of the tri-linear map at the parameter centre.
//   scaled Jacobian: min over the 9 samples of det[e1,e2,e3] / (|e1||e2||e3|), in [-1, 1], 1 for a cube
//     (Verdict's hex_scaled_jacobian);
//   condition: max over the 9 samples of ||J||_F ||J^-1||_F / 3 = ||J||_F ||adj J||_F / (3 det J), 1 for a cube
//     (Verdict's hex_condition);
//   edge ratio: longest / shortest of the 12 edges (Verdict's hex_edge_ratio).
// Degenerate elements are never reported as good (where Verdict returns its DBL_MAX sentinel, or a value of
// the wrong sign): a zero-length edge or axis gives scaled Jacobian -1, condition and edge ratio +infinity; a
// non-positive determinant gives condition +infinity.
//
// Arithmetic: floating point (measurements). Validity and inversion counts (`inverted`) use the exact certificate
// of exact/hex_validity.h (det J > 0 on the whole element, not only at the corners).
// Complexity: O(1) per hex; summarize_jacobians O(hexes), parallel, deterministic (reduction in index order).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "exact/hex_validity.h"

namespace hexref {

using HexPoints = std::array<Vec3, 8>;

HexPoints hex_points(const HexMesh& mesh, size_t hex);

// The 8 corner determinants (index 0-7) and the centre determinant of the principal axes (index 8, which is
// 64 times the tri-linear Jacobian at the centre).
std::array<double, 9> jacobian_determinants(const HexPoints& x);
double scaled_jacobian(const HexPoints& x);
// The 9 samples' scaled determinants (corners 0-7, the centre 8; -1 where degenerate; in [-1, 1] up to rounding):
// scaled_jacobian is their minimum, capped at 1 and floored at -1, so a search for the minimum's ascent can follow
// each sample that ties for it.
std::array<double, 9> scaled_jacobian_samples(const HexPoints& x);
double condition_number(const HexPoints& x);
double edge_ratio(const HexPoints& x);
// The three at once, on shared edges and frames (the quality summary): bitwise the values of the three calls.
struct HexShape {
  double scaled_jacobian, condition, edge_ratio;
};
HexShape hex_shape(const HexPoints& x);
// True when every corner determinant is > 0, decided exactly (orient3d). Necessary, not sufficient, for a valid
// hex: validity is exact::hex_certified_valid.
bool corners_positive_exact(const HexPoints& x);

// Per hex of a mesh: the certificate's verdict (exact::HexValidity, or kMissingVertex when the hex names a vertex
// that does not exist) and its distortion bound (min det J / max det J, certified from below). Parallel, written
// by index: identical for every thread count.
inline constexpr int8_t kMissingVertex = 8;
struct HexCertificates {
  std::vector<int8_t> validity;
  std::vector<double> distortion;
  bool valid(size_t hex) const { return validity[hex] == static_cast<int8_t>(exact::HexValidity::Valid); }
};
HexCertificates certify_hexes(const HexMesh& mesh);

double scaled_jacobian(const HexMesh& mesh, size_t hex);
// The smallest scaled Jacobian of the mesh (1 when it has no hex); in parallel, the same for every thread count.
double minimum_scaled_jacobian(const HexMesh& mesh);
double condition_number(const HexMesh& mesh, size_t hex);

struct JacobianSummary {
  int64_t inverted = 0;  // hexes not certified valid: invalid at a corner or inside, or degenerate
  int64_t valid = 0, invalid_corner = 0, invalid_interior = 0, degenerate = 0;
  double min_distortion = 1;  // the smallest certified lower bound of min det J / max det J (<= 0 if not valid)
  double min_scaled_jacobian = 1;
  double mean_scaled_jacobian = 0;
  double max_condition = 1;
  double max_edge_ratio = 1;
  // Scaled Jacobian histogram: bin i counts values in [i/10, (i+1)/10) (bin 9 includes 1); values < 0 are
  // counted in `below_zero`, not in the bins.
  std::array<int64_t, 10> histogram{};
  int64_t below_zero = 0;
};
// Scaled Jacobians in parallel, written by index, then summed in hex order: identical for every thread count.
JacobianSummary summarize_jacobians(const HexMesh& mesh);
// The same from certificates already made (I-JAC's, invariants/mesh_invariants.h), so each hex is certified once.
JacobianSummary summarize_jacobians(const HexMesh& mesh, const HexCertificates& certificates);

// The scaled Jacobian's minimum and mean alone, the same values as summarize_jacobians gives, without
// certifying (for stages that report what they did to the quality; the invariants certify).
struct ScaledJacobianStats {
  double min = 1, mean = 0;
};
ScaledJacobianStats scaled_jacobian_stats(const HexMesh& mesh);
// Every hex's scaled Jacobian, by index (-1 for a hex with a missing vertex), in parallel.
std::vector<double> scaled_jacobians(const HexMesh& mesh);

}  // namespace hexref
