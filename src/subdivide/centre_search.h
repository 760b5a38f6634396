// The centre of a piece (paper S20 (ii), boundary-cells.md "A measured caution"): every corner determinant of
// the piece's hexes that involves the centre is an affine function of the centre's position, so positivity is
// a linear feasibility problem in three unknowns. This searches for the centre maximising the smallest
// normalised determinant (deterministic projected subgradient ascent from the vertex average), and the caller
// then re-checks every hex exactly: the search is a construction, the decision stays exact.
// Arithmetic: floating point.
#pragma once
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

// hexes: the piece's hexes; x: vertex positions, x[centre] the starting point (modified in place to the best
// point found). Returns the smallest normalised determinant at the result (> 0 means every constraint holds
// in floating point).
double search_centre(const std::vector<Hex>& hexes, std::vector<Vec3>& x, uint32_t centre);

}  // namespace hexref
