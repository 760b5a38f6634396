// Corner Jacobians and the scaled Jacobian of a hex (paper S53-S54, Verdict's definitions, VTK order).
// The scaled Jacobian of a corner is det[e1,e2,e3] / (|e1||e2||e3|) with e_i the edges to its 3 neighbours;
// the hex's value is the minimum over its 8 corners (Verdict adds the centre; see spec/quality.md). A corner
// with a zero-length edge gets -1 (degenerate is never reported as good).
// Arithmetic: floating point (a measurement); inversion counts use exact orient3d.
#pragma once
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

double scaled_jacobian(const HexMesh& mesh, size_t hex);
// The 3D condition number ||J||_F ||J^-1||_F / 3, maximised over the 8 corners (1 for a cube; +infinity for a
// corner with a non-positive determinant: degenerate is never reported as good).
double condition_number(const HexMesh& mesh, size_t hex);

struct JacobianSummary {
  int64_t inverted = 0;  // hexes with a corner determinant <= 0 (exact)
  double min_scaled_jacobian = 1;
  double mean_scaled_jacobian = 0;
  double max_condition = 1;
};
// Scaled Jacobians in parallel, written by index, then summed in hex order: identical for every thread count.
JacobianSummary summarize_jacobians(const HexMesh& mesh);
// The same, counting as inverted the hexes with bad_corner[e] in [0, 8): the exact per-hex result of I-JAC
// (nonpositive_corners, invariants/mesh_invariants.h), so the exact orient3d runs once per corner.
JacobianSummary summarize_jacobians(const HexMesh& mesh, const std::vector<int8_t>& bad_corner);

}  // namespace hexref
