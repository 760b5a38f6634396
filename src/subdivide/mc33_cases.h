// Paper step S38: the marching-cubes-33 case of a boundary cell, for the report, the case-table coverage
// invariant and the tunnel rule ("cells in tunnel cases are split further").
//
// The base case (0..14, Lorensen's numbering) is found from the structure of the minority corner set
// (its size and the cube edges among its corners), which is invariant under the 24 rotations and under
// complement. Chiral case pairs 11 / 14 are told apart by the handedness of the corner path (hexref's
// convention, see spec/subdivision.md). The subcase follows Chernyaev's scheme from the face decisions
// (how many ambiguous faces join the minority corners) and from an interior test: the trilinear
// interpolant sampled on a 9x9x9 grid joins two pieces of one side ("tunnel").
// Arithmetic: combinatorial, plus floating-point sampling for the interior test (it only requests a
// further split; the mesh is valid either way).
#pragma once
#include <array>
#include <string>

#include "subdivide/boundary_cell.h"

namespace hexref {

struct Mc33Case {
  int base = 0;          // 0..14
  std::string name;      // e.g. "6.1.2"
  bool tunnel = false;   // the interior test joins two pieces of one side
  int joined_faces = 0;  // ambiguous faces on which the minority corners are joined
  int ambiguous_faces = 0;
};

int mc33_base_case(const std::array<bool, 8>& inside);
Mc33Case classify_mc33(const std::array<bool, 8>& inside, const std::array<double, 8>& value, const CellCut& cut);

}  // namespace hexref
