// Invariants of the exact radial scaffold (spec/scaffold.md, spec/invariants.md). Pure functions returning reports;
// none reuses the code it checks (they read only the points and hexes).
//
// Arithmetic: exact rationals. I-SCAF-VOL integrates the tri-linear Jacobian determinant exactly (it has degree
// <= 2 in each parameter, so the 3x3x3 Simpson rule is exact) and compares the sum with the box volume.
#pragma once
#include "core/invariant_report.h"
#include "core/vec3.h"
#include "scaffold/radial_scaffold.h"

namespace hexref::scaffold {

InvariantReport check_scaffold_hexes(const ExactScaffold& s);  // I-SCAF-HEX8: 8 distinct valid ids per hex
// I-SCAF-CONF: every face is shared by exactly two hexes with opposite orientation, or lies in a face of the box;
// no two points share coordinates.
InvariantReport check_scaffold_conformity(const ExactScaffold& s, const Box3& box);
InvariantReport check_scaffold_jacobians(const ExactScaffold& s);
// The blocks rounded to doubles keep every corner determinant positive (exact orient3d on the doubles; I-JAC's
// corner stage). The radial construction guarantees it in rationals; rounding can flip a nearly flat corner. The
// whole-block certificate is the shaped blocks' check (block_shaping.h), after the points have moved.
InvariantReport check_block_corners(const HexMesh& blocks);  // I-SCAF-JAC: all 8 corner determinants > 0
InvariantReport check_scaffold_volume(const ExactScaffold& s, const Box3& box);  // I-SCAF-VOL: sum == box volume

mpq_class trilinear_volume(const std::array<QPoint, 8>& corners);  // VTK order; exact

}  // namespace hexref::scaffold
