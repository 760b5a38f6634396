// Paper steps S35-S38 and Figure 4, in the reading of shared/design/boundary-cells.md (recorded in
// spec/subdivision.md): a boundary cell is cut along its marching-cubes surface into pieces, one per
// connected same-side region of the cube's surface, and each piece is later midpoint-subdivided.
//
// Local numbering: corners 0..7 (VTK order), the cut point of cube edge e (kHexEdges order) is 8+e.
// Face ambiguities are resolved by the asymptotic decider of the bilinear interpolant (sign of
// |v_a v_c| - |v_b v_d|, decided exactly by exact/compare_products.h); a loop of cut points on the cube's
// surface always bounds one cap polygon, so every piece is a topological ball whose vertices all have degree 3.
// Arithmetic: the decider is exact on the given doubles; everything else is combinatorial.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace hexref {

struct CellPiece {
  bool inside = false;                        // on the inner side of the separating surface
  std::vector<std::vector<int>> faces;        // local vertex cycles, counter-clockwise seen from outside the piece
  std::vector<int> face_cube_face;            // per face: the cube face (0..5) it lies in, or -1 for a cap polygon
};

struct CellCut {
  std::array<bool, 12> edge_cut{};            // cube edges whose end corners lie on different sides
  std::array<int8_t, 6> face_joined{};        // per cube face: -1 no ambiguity, 1 inside corners joined, 0 separated
  std::vector<CellPiece> pieces;
};

// inside[c]: corner c on the inner side; value[c]: a signed distance-like value whose magnitude feeds the
// face decider (only |value| is used).
CellCut cut_boundary_cell(const std::array<bool, 8>& inside, const std::array<double, 8>& value);
// The same with the ambiguous faces decided by the caller: joined[f] = 1 joins the inside corners of face f,
// 0 separates them (ignored on faces that are not ambiguous). Neighbouring cells must pass the same value for
// a shared face.
CellCut cut_boundary_cell(const std::array<bool, 8>& inside, const std::array<double, 8>& value,
                          const std::array<int8_t, 6>& joined);

// The asymptotic decider's choice per face (-1 where the face is not ambiguous).
std::array<int8_t, 6> decide_faces(const std::array<bool, 8>& inside, const std::array<double, 8>& value);

// A "bridge": a piece whose corners are connected only through the joined region of ambiguous face f, so that
// separating f would split the piece. One centre cannot see along a bridge (its midpoint subdivision can be
// inverted), so the final split separates such faces where the neighbour allows it (spec/subdivision.md).
bool face_makes_bridge(const std::array<bool, 8>& inside, const std::array<int8_t, 6>& joined, int f);

}  // namespace hexref
