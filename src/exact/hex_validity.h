// Certified validity of a trilinear hex: det J > 0 on the whole closed parameter cube, not only at the corners.
//
// The hex x(u,v,w) = sum N_i(u,v,w) x_i (VTK order, core/hex_mesh.h) has det J = det[x_u, x_v, x_w], a polynomial
// of degree 2 in each of u, v, w that equals the corner determinants at the corners and can be negative between
// them while every corner is positive (Ushakova 2011). Method (Johnen, Weill & Remacle 2017, arXiv 1706.01613):
//   0. (hex_certified_valid only) a cheaper sufficient condition, centre_bound_proves_valid below;
//   1. the 8 corner determinants by exact orient3d (a corner <= 0: InvalidCorner);
//   2. det J on the 3x3x3 grid {0, 1/2, 1}^3, turned into its 27 Bernstein coefficients of degree (2,2,2) by
//      (f0, f_half, f1) -> (f0, 2 f_half - (f0 + f1) / 2, f1) along each axis; det J lies in their convex hull;
//   3. every coefficient > 0: Valid. Otherwise split the cube at 1/2 along each axis by de Casteljau on the
//      coefficients (no re-evaluation) and recurse on each sub-cube; a sub-cube corner coefficient is det J at
//      that corner, so one <= 0 is an exact witness (InvalidInterior, or InvalidCorner on a hex corner);
//   4. a sub-cube below kMaxDepth, or more than kMaxCubes sub-cubes in all (kMaxExactCubes in rationals, which run
//      when the filtered subdivision ends undecided):
//      Degenerate (min det J is 0, or so close to it that the bound cannot separate it; never counted as valid).
//
// Arithmetic: every coefficient is a cubic polynomial of the corner coordinates with dyadic weights, and every
// de Casteljau step is dyadic, so the whole test is exact in rationals. It runs first in plain doubles against an
// a-priori error bound (every coefficient above it: valid), then the subdivision with FilteredNumber
// (exact/filtered_number.h: doubles with a certified absolute error bound); a sub-cube corner whose sign it cannot
// certify is det J at that corner, evaluated exactly (GMP rationals) and put back as its rounding; when the
// filtered subdivision ends undecided the whole test runs again from the corners in GMP rationals (mpq_class),
// every sign exact. The
// answer is therefore the one of exact arithmetic on the given doubles, always. Witness coordinates are
// dyadic with at most kMaxDepth bits, so exact in double; the witness value is det J there, evaluated exactly
// and rounded to double.
#pragma once
#include <array>
#include <cstdint>

#include "core/vec3.h"

namespace hexref::exact {

enum class HexValidity : int8_t {
  Valid = 0,            // det J > 0 on the closed unit cube (proved)
  InvalidCorner = 1,    // det J <= 0 at a corner of the hex (witness: that corner)
  InvalidInterior = 2,  // every corner > 0, det J <= 0 at the witness (an edge, face or interior point)
  Degenerate = 3,       // undecided at the subdivision bound: min det J is 0 or within the bound; not valid
};
const char* validity_name(HexValidity v);  // "valid", "invalid-corner", "invalid-interior", "degenerate"

struct HexCertificate {
  HexValidity validity = HexValidity::Valid;
  std::array<double, 3> witness{};  // (u, v, w) in [0, 1]^3 where det J <= 0 (invalid only)
  double witness_det = 0;           // det J at the witness (exact value rounded to double; <= 0)
  int corner = -1;                  // the hex corner (VTK index) when the witness is one, else -1
  // Certified lower bound of min det J / max det J over the cube (Gmsh's "minJ/maxJ", distortion): in (0, 1]
  // for a valid hex (1 for a parallelepiped), <= 0 otherwise; from the sub-cubes that decided the verdict.
  double distortion = 0;
  bool exact_fallback = false;      // the rational path decided (the filter could not)
  int cubes = 0;                    // sub-cubes examined (1 when the top-level coefficients decided)
};

inline constexpr int kMaxDepth = 16;
inline constexpr int kMaxCubes = 4096;       // the filtered subdivision's budget
inline constexpr int kMaxExactCubes = 4096;  // the rational one's, run when the filtered one ends undecided

// The full certificate of one hex (corners in VTK order).
HexCertificate certify_hex(const std::array<Vec3, 8>& corners);
// certify_hex(x).validity == Valid, without the witness and distortion work when it is not.
bool hex_certified_valid(const std::array<Vec3, 8>& corners);

// A sufficient condition, cheaper than the coefficients (hex_certified_valid tries it first): det J's value at
// the centre against the spread of the edge vectors (Hadamard's bound; derivation at the definition). True
// proves Valid; false decides nothing.
bool centre_bound_proves_valid(const std::array<Vec3, 8>& corners);

// The 27 Bernstein coefficients of det J, index i + 3 j + 9 k for the coefficient at (i/2, j/2, k/2), in
// double (rounded; for measurements and tests). Their mean is the hex's volume.
std::array<double, 27> jacobian_bernstein_coefficients(const std::array<Vec3, 8>& corners);

}  // namespace hexref::exact
