// Crease fit: the last position stage brings the mesh's interface edges onto the input's creases (issue 4,
// beyond the paper; spec/smoothing.md, "crease fit").
//
// The cut-cell interface chamfers a crease, and feature capture (features/feature_capture.h) moves whole chains,
// which the exact gate mostly refuses where the hexes beside the crease are thin (fandisk level 6: 16 of 770 chain
// vertices moved; most of the refused hexes invert). Here the measure of features/crease_distance.h drives
// single-vertex moves: for every crease sample (points every tau_r / 4 along the sharp input edges, feature
// corners included) farther than goal * tau_r from every interface edge, the nearest movable interface vertices
// of the sample's object (up to 8, within 3 tau_r, nearest first, ties by id) are tried in turn; the first that
// can goes the largest fraction t in {1, 1/2, ..., 1/32} of the way to a target (tried in order: the feature
// corner when the sample is one; otherwise the vertex's nearest point of the creases, then the sample) such that
//   - the sample gets strictly closer to the interface edges at the vertex,
//   - the vertex stays within max(tau_r, its distance before) of its surface (the accuracy bound keeps holding),
//   - every hex around the vertex stays certified valid (the move gate, quality/move_gate.h: det J > 0 on the
//     whole hex, exact),
//     a scaled Jacobian of at least min(its value before, max(min_quality, m)) with m the mesh's current minimum,
//     or, when no move passes that, at least min(its value before, m), and a condition number and an edge ratio
//     of at most max(its value before, the mesh's maximum before the fit) (the scaled Jacobian alone lets a hex
//     be squashed flat: measured, fandisk level 6 max condition 21 -> 1193 without these two bounds).
// A vertex moves at most once a pass; `passes` passes make a round (moves accumulate fractions). After each round
// the local optimisation (smooth/quality_optimisation.h, with the same condition and edge-ratio caps) works on the
// hexes below its target within two hex rings of the moved vertices, the crease vertices sliding on their
// surface but never away from the creases: it makes room for the next round (measured, fandisk level 6: one round
// of 8 passes leaves max 1.68 tau_r, 16 rounds of 4 passes 0.96). Neither stage inverts a hex, lowers the mesh's
// minimum scaled Jacobian or raises its maximum condition number or edge ratio, by construction. Box vertices,
// hanging nodes and their masters stay. A moved vertex is tagged Edge (Corner at a feature corner).
//
// Arithmetic: positions, distances and the quality bounds in floating point; the validity gate exact.
// Deterministic: sequential over the samples in order (objects, then the canonical segment order); the
// optimisation is sequential too; the result does not depend on the thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"
#include "octree/surface_index.h"
#include "smooth/quality_optimisation.h"

namespace hexref {

struct CreaseFitOptions {
  int rounds = 16;           // rounds of (passes, then the local optimisation); 0: off
  int passes = 4;            // sweeps over the samples per round
  double goal = 0.5;         // samples farther than goal * tau_r from the interface edges are worked on
  double min_quality = 0.3;  // the smoothing's quality floor (0: positivity only)
};

struct CreaseFitStats {
  int rounds_performed = 0, passes_performed = 0;
  int64_t samples = 0;
  int64_t far_before = 0, far_after = 0;  // samples farther than goal * tau_r, before and after
  int64_t moves_full = 0, moves_partial = 0;
  int64_t optimiser_moves = 0;  // moves kept by the local optimisation between the rounds
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;  // of the mesh (measured when it ran)
};

// tags (per vertex, or empty): a moved Smooth vertex becomes Edge (Corner when pulled onto a feature corner), so
// later stages keep it on the crease. optimise: the local optimisation run after each round (sweeps = 0: none).
void fit_creases(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureCurves>& curves,
                 const SurfaceIndex& surfaces, double tau, const CreaseFitOptions& options,
                 const OptimiseOptions& optimise, std::vector<FeatureTag>& tags, CreaseFitStats& stats);

}  // namespace hexref
