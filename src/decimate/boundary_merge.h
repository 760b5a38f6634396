// Paper S59 (section 3.3, Mesh Decimation (b)): boundary cell merging. Two hexes of one region and one level
// that share a face F, each with exactly one boundary face (a face against another region), the two boundary
// faces meeting in an edge of F, and their normals within --merge-angle, become one hex: the 2x1x1 block of
// their 8 outer corners. F's 4 vertices become hanging nodes, each the midpoint of a long edge of the merged
// hex (HangingNode kind 2); the finer faces of the neighbours cover the merged hex's long faces 2:1 (I-CONF,
// invariants/face_coverage.h).
//
// Runs after smoothing, as in the paper, so the hanging nodes are moved onto their edge midpoints; a merge is
// kept only when that move and the merged hex pass the smoother's gate (spec/smoothing.md, S59):
//   - every hex touched (the merged one, and each hex around a moved node) is certified valid (det J > 0 on the
//     whole hex: the move gate, quality/move_gate.h) and has a scaled Jacobian >= min(its value before, max(min_quality, the mesh minimum before
//     merging)), the merged hex's "before" being the smaller of its two parts': merging never lowers the mesh's
//     minimum scaled Jacobian and never inverts a hex;
//   - every moved node on an interface stays within the tolerance of the surfaces (exact comparison);
//   - no moved node is a feature vertex (a crease stays where capture and smoothing put it).
// One level of constraints: a pair is skipped when one of its hexes holds a node an earlier merge made hanging,
// or when its face F holds a vertex of an earlier merged pair. Then the hexes across a merged hex's long faces
// (they hold its hanging nodes) are never merged, so every covered face has exactly two finer faces; every
// hanging node has one master edge whose ends are never hanging and never move. Merged hexes may share an end
// face, an end-face edge or a corner. Hexes with a vertex on the box, a hanging node or a master of one (the
// adaptive 2:1 constraints) are not merged.
// Greedy and single pass, in ascending (angle, smaller hex id, larger hex id) order: deterministic.
//
// Arithmetic: the exact hex certificate for validity, exact distance comparison for the tolerance; normals, angles,
// scaled Jacobians and volumes in floating point (measurements and thresholds, not topological decisions).
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/vec3.h"
#include "features/feature_detection.h"
#include "octree/surface_index.h"

namespace hexref {

struct BoundaryMergeOptions {
  double max_angle_degrees = -1;  // < 0: off (the default; --merge-angle DEG)
  double min_quality = 0.3;       // the smoothing gate's q (--smooth-quality)
};

struct BoundaryMergeStats {
  bool enabled = false;
  int64_t candidates = 0;          // pairs meeting the combinatorial rule and the angle
  int64_t merged = 0;
  int64_t skipped_adjacent = 0;    // holding a node an earlier merge made hanging, or F touching an earlier pair
  int64_t refused_feature = 0, refused_inverted = 0, refused_quality = 0, refused_distance = 0;
  int64_t hanging_added = 0;
  double max_angle_merged = 0;     // degrees
  double volume_moved = 0;         // sum over merges of |vol(merged) - vol(A) - vol(B)| (the "vacant region")
  double min_scaled_jacobian_before = 1, min_scaled_jacobian_after = 1;
};

// tags: per vertex (empty: no features). tolerance: the rounded tolerance (interface-to-surface bound).
void merge_boundary_cells(HexMesh& mesh, const Box3& domain, const SurfaceIndex& surfaces, double tolerance,
                          const std::vector<FeatureTag>& tags, const BoundaryMergeOptions& options,
                          BoundaryMergeStats& stats);

}  // namespace hexref
