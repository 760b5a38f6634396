// The steepest ascent of the minimum of several smooth functions at a point where they tie: the point of the
// convex hull of their gradients nearest the origin, x. Every gradient g has g . x >= |x|^2, so along x all of
// them rise, and no unit direction raises their minimum faster; x = 0 when the point is stationary for the
// minimum (some convex combination of the gradients vanishes). Used by the lift's joint moves.
//
// Arithmetic: floating point (Wolfe's minimum-norm-point algorithm on the vectors' Gram matrix; they are few).
#pragma once
#include <vector>

namespace hexref {

// vectors: equal lengths; empty gives an empty result.
std::vector<double> shortest_in_hull(const std::vector<std::vector<double>>& vectors);

}  // namespace hexref
