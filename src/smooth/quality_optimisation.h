// Local optimisation of the worst hexes after centroid smoothing (paper S57: "a goal, not a method"; beyond the
// paper, spec/smoothing.md).
//
// The centroid rules raise the mean quality but cannot open the corners that limit the minimum (a cut point on a
// cell edge that meets the surface at a grazing angle, or a clamped cut). This stage moves one vertex at a time
// (Gauss-Seidel: the hexes below the target, worst first, then hex index; their vertices in id order, each once a
// sweep) to raise the minimum scaled Jacobian of the hexes around it: a pattern search over the 6 axis directions
// and the numerical gradient of the worst incident hex, with steps of 1/4 down to 1/32 of the vertex's mean edge
// length (the first step length with an improving direction is taken). A move is kept only when the minimum over
// the incident hexes strictly rises and every incident hex stays certified valid (the move gate,
// quality/move_gate.h: det J > 0 on the whole hex, exact). So the mesh's minimum scaled Jacobian never decreases
// and no hex inverts, by construction. (A Jacobi variant, independent sets of winning moves, was measured:
// order-free, but fandisk level 6 stopped at 0.224 against 0.309 and took twice as long.)
//
// Which vertices move: volume vertices freely; smooth interface vertices (tag Smooth) are projected back onto their
// object's surface after the move (the interface keeps conforming); domain-box vertices within their box face or
// along their box edge (their plane coordinates kept exactly, so I-VOL holds); box corners, tagged feature
// vertices, hanging nodes and their masters stay where they are (so the features and I-HANG are untouched).
//
// Arithmetic: positions and the objective in floating point; the validity gate exact. Deterministic and
// independent of the thread count (sequential over a sorted list), but the order follows hex and vertex numbers,
// so an input with its axes swapped gets the mirrored combinatorics with slightly different positions.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"
#include "octree/surface_index.h"
#include "smooth/csr.h"

namespace hexref {

struct OptimiseOptions {
  int sweeps = 4;        // passes over the work list (0: off)
  double target = 0.5;   // hexes with a scaled Jacobian below this are worked on
  // When > 0: a move is also refused when a hex around the vertex ends with a condition number (edge ratio)
  // above max(its value before, this); the crease fit passes the mesh's maxima before it.
  double max_condition = 0, max_edge_ratio = 0;
};

struct OptimiseStats {
  int sweeps_performed = 0;
  int64_t vertices_visited = 0;
  int64_t moves_kept = 0;
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;
};

// The minimum's lift (after the crease fit; beyond the paper, spec/smoothing.md): the sweeps above stall where two
// hexes around a vertex tie for the minimum (a move that raises one lowers the other) and leave it to the order of
// the sweep. The lift works only on the hexes within `margin` of the mesh's current minimum, in rounds until a
// round moves nothing: each of their movable vertices, repeatedly, takes the pattern-search position that keeps
// the minimum of its hexes (never lower) and raises the mean of their scaled Jacobians clamped at the target. The
// directions include the steepest ascent of the minimum of each pair of its lowest hexes (the shortest vector of
// the segment between their gradients), which is where a tie is broken. Same gate and roles as above, and no hex
// may end with a condition number or edge ratio above max(its own, the mesh's maximum before the lift).
// Where a round of single moves moves nothing, the joint moves (smooth/joint_lift.cpp): for each hex within
// group_margin of the minimum, worst first, the movable corners of it and of its neighbours within group_margin
// of it (at most 32) move together along the steepest ascent of the minimum of every tied sample (corner or
// centre) of their lowest hexes (smooth/steepest_ascent.h), crease vertices sliding beside their crease and
// interface vertices beside their surface; kept when the minimum of all their hexes strictly rises and the same
// gate passes. Then single moves again. So the run without joint moves is a prefix of the run with them.
struct LiftOptions {
  int rounds = 60;       // 0: off (a round of single moves that moves nothing, then joint moves, counts one)
  double margin = 0.05;  // hexes below min(target, mesh minimum + margin) are worked on
  double target = 0.5;
  int repeats = 16;      // moves of one vertex (or one group) in a row
  // The joint moves after each round's single moves (0: none): the groups of the hexes below the mesh's minimum
  // plus this, each group the movable corners of a hex and of its neighbours within this of it.
  double group_margin = 0.01;
};

struct LiftStats {
  int rounds_performed = 0;
  int64_t moves_kept = 0;
  int64_t group_moves_kept = 0;
  int64_t capped_moves_kept = 0;  // of these, found only with the shape caps among the ascent's functions
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;
};

// curves (per object, or empty): with them an Edge-tagged vertex (a crease vertex) may move too, projected onto
// its surface like a smooth vertex, but only to where it is not farther from the input's creases than before
// (so the crease fit's work is kept); without them it stays. focus (per hex, or empty: all): only the flagged
// hexes below the target are worked on (and the stats' minima are not measured). around (or null: built here): the
// hexes around each vertex of this mesh (a caller that calls it again and again builds them once).
void optimise_worst_hexes(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                          const std::vector<FeatureTag>& tags, const SurfaceIndex& surfaces, const OptimiseOptions& options,
                          OptimiseStats& stats, const std::vector<FeatureCurves>& curves = {},
                          const std::vector<char>& focus = {}, const Csr* around = nullptr);

// curves as above (crease vertices move only where they are not farther from the creases).
void lift_minimum(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
                  const SurfaceIndex& surfaces, const LiftOptions& options, LiftStats& stats,
                  const std::vector<FeatureCurves>& curves = {});

}  // namespace hexref
