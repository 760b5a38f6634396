// Distance fit: the last smoothing stage pulls interface vertices that are still farther than the tolerance from
// their surface towards it (beyond the paper; spec/smoothing.md, "distance fit").
//
// Centroid smoothing projects interface vertices onto the surface, but the Jacobian gate undoes a whole move when
// any hex around the vertex would invert or drop below the quality floor, so a vertex whose every full move is
// refused stays at its cut point, which can lie beyond the tolerance (a clamped cut, or a cut point interpolated
// between corners whose nearest surface parts differ); feature corners the smoother keeps fixed can lie there too.
// Here each such vertex v goes to the largest fraction t in {1, 1/2, ..., 1/64} of the way to a target (tried in
// order: for a corner-tagged vertex the nearest input corner, for a feature vertex the nearest point of the
// input's feature curves, for every vertex the nearest point of its surface) that brings v closer to its surface
// and for which every hex around v stays certified valid (the move gate, quality/move_gate.h: det J > 0 on the
// whole hex, exact)
// and a scaled Jacobian of at least min(its value before, min_quality); when no fraction passes, at least the
// mesh's minimum before the fit. So no hex inverts, the mesh's minimum scaled Jacobian does not decrease, and v
// only gets closer to its surface (a group move's other interface vertices stay within max(tolerance, before)).
//
// Group moves (group_moves): a vertex still far after those passes moves with neighbours, by the same rule (the
// largest fraction towards a target that brings it closer; every hex around a moved vertex certified valid, with a
// scaled Jacobian of at least min(before, min_quality), then at least the mesh's minimum before the fit), each
// neighbour by a weight times v's displacement: each edge neighbour alone, the vertices of v's hexes of one
// region, all of v's hexes, then two and three rings of hexes with weights falling linearly. A moved interface
// neighbour must end within max(tolerance, its distance before) of its surface; feature vertices, box vertices and
// hanging nodes with their masters are not carried. After each pass the local optimisation
// (quality_optimisation.h) works on the hexes within two rings of the moved vertices. Why: a cut point whose
// nearest surface lies across a part thinner than a cell (a thin-part snap: the part's one-cell piece sits around
// the snapped corner, up to tau_r plus a clamped cut away from the part), or beside a hex flattened along a crease,
// cannot move alone without inverting a hex (measured: spec/smoothing.md).
//
// Which vertices: interface vertices that are neither on the domain box nor hanging nodes or their masters.
// Sequential in vertex order, `passes` times (a move can free a neighbour's): deterministic, independent of the
// thread count.
// Arithmetic: positions, distances and the quality bound in floating point; the validity gate exact.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"
#include "octree/surface_index.h"

namespace hexref {

struct DistanceFitOptions {
  int passes = 4;            // 0: off
  double min_quality = 0.3;  // the smoothing's quality floor (0: positivity only)
  bool group_moves = true;   // then move each vertex still far together with neighbours (see above)
};

struct DistanceFitStats {
  int passes_performed = 0;
  int64_t far_before = 0;     // interface vertices farther than the tolerance from their surface, before
  int64_t far_after = 0;      // and after (those pinned by the rules above are counted too)
  int64_t moves_full = 0;     // moves onto the target (t = 1)
  int64_t moves_partial = 0;  // moves of a fraction t < 1
  int64_t moves_group = 0;    // group moves (a far vertex with neighbours)
  double max_distance_before = 0, max_distance_after = 0;  // over interface vertices, to their own surface
};

void fit_interface_distance(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                            const std::vector<FeatureTag>& tags, const std::vector<FeatureCurves>& curves,
                            const SurfaceIndex& surfaces, double tolerance, const DistanceFitOptions& options,
                            DistanceFitStats& stats);

}  // namespace hexref
