// Digital topology of a lattice point's 3x3x3 neighbourhood (Bertrand & Malandain's topological numbers), for the
// corner snaps of the final split (corner_snapping.h): moving a corner to the other region keeps the topology of
// both sides iff the corner is a simple point, and a thin-part snap may only extend one part of its target side.
//
// A neighbourhood is the membership of the 27 points around p, index (dx+1) + 3 (dy+1) + 9 (dz+1); the centre
// (index 13) is p itself and is ignored. Arithmetic: combinatorial only.
#pragma once
#include <array>

namespace hexref {

using Neighbourhood = std::array<bool, 27>;
constexpr int kNeighbourhoodCentre = 13;

enum class Adjacency { Six, TwentySix };

// The components of the members (the centre excluded), 6- or 26-adjacent; with must_touch_centre, only those
// holding a point 6-adjacent to the centre count.
int components_around(const Neighbourhood& member, Adjacency adjacency, bool must_touch_centre);

// The members restricted to the 18-neighbourhood (the block's 8 corners dropped).
Neighbourhood in_18_neighbourhood(const Neighbourhood& member);

// T26(p, X) = 1 and T6(p, complement of X) = 1: p is simple for the (26, 6) pair.
bool simple_26_6(const Neighbourhood& x);

// p may leave X without changing the topology of X or of its complement under either adjacency pair, (26, 6) and
// (6, 26). The cut cells' face decisions follow neither fixed pair, so the snaps need both.
bool simple_point(const Neighbourhood& x);

// p joins exactly one 26-component of `target` and touches it through a face (T26 = 1, T6 >= 1): adding p to
// `target` makes no island and joins no two parts the input may keep apart.
bool joins_once(const Neighbourhood& target);

}  // namespace hexref
