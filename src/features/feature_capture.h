// Feature capture (S49, beyond the per-vertex tags of S42-S45): the cut-cell interface chamfers a crease (the
// tagged vertices form a band, no edge runs along the crease), so for each crease of the input (a polyline between
// feature corners, features/feature_curves.h) a chain of interface edges is chosen and put on it:
//   the chain runs from the interface vertex nearest to the crease's first point to the one nearest to its last
//   (a closed crease: through the one nearest to its middle point and back), along the shortest path on the
//   object's interface edges inside the tube of radius 1.5 tau around the crease, an edge (a, b) costing
//   |a - b| (1 + 4 (d(a) + d(b)) / (2 tau)) with d the distance to the crease, so the path hugs it;
//   the chain moves as a whole, each vertex to its closest point on the crease (the ends: onto the crease's end
//   points); then every moved vertex of a hex that is not certified valid (the move gate, quality/move_gate.h) or fell below min(its scaled Jacobian
//   before, quality_floor) is put back, until no hex is bad (one vertex at a time would kink the chain).
// The result replaces the band tags for the smoothing: Edge on chain vertices, Corner on chain ends that are
// feature corners, Smooth elsewhere; the crease rule then slides chain vertices along their crease.
//
// Arithmetic: floating point for paths and positions; the gate exact. Deterministic: creases in canonical order,
// Dijkstra with ties broken by vertex id, a vertex claimed by the first chain that reaches it.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"

namespace hexref {

struct CaptureStats {
  int64_t creases = 0, creases_captured = 0;  // captured: a path was found
  int64_t vertices_moved = 0, moves_refused = 0;
};

std::vector<FeatureTag> capture_features(HexMesh& mesh, const InterfaceSet& iface,
                                         const std::vector<FeatureCurves>& curves, double tau, double quality_floor,
                                         CaptureStats& stats);

}  // namespace hexref
