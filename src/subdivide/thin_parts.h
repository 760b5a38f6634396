// Thin parts: walls (an object thinner than a leaf cell) and gaps (its exterior thinner than a leaf cell) that the
// corner sampling of S34 does not see. A leaf edge whose two corners lie in one region but which the surface
// crosses (an even number of times, at least twice) passes through such a part; where the missed part is a wall,
// the interface gets a hole in it (one handle too many), where it is a gap, a bridge across it.
// find_thin_edges lists those edges (thin_part_repair.h snaps corners into them); summarize_thin_parts says
// where they are, for the report when an interface's topology differs from its surface's.
//
// Arithmetic: corner regions are exact (CornerField); the crossing positions are floating point
// (SurfaceIndex::crossings) and only choose edges and report widths, they never decide a region.
#pragma once
#include <cstdint>
#include <vector>

#include "octree/surface_index.h"
#include "subdivide/cell_tree.h"
#include "subdivide/vertex_classification.h"

namespace hexref {

struct ThinEdge {
  BlockPoint a, b;    // the leaf edge's corners (a block's view of each), key of a < key of b
  int object = 0;     // 0-based: the object whose surface crosses it
  bool wall = false;  // true: the part between the crossings is inside the object (its corners are not)
  double width = 0;   // model units: the narrowest such part along the edge
  Vec3 at;            // the middle of that part
};

struct ThinSpot {
  int object = 0;
  bool wall = false;
  Vec3 at;            // the narrowest edge of the spot
  double width = 0;
  int64_t edges = 0;  // thin edges within kSpotRadius leaf edges of `at`
};

struct ThinParts {
  int64_t edges = 0;      // thin edges in all
  int64_t wall_edges = 0;
  double leaf_edge = 0;   // the longest side of a leaf cell: parts narrower than it may be missed
  std::vector<ThinSpot> spots;  // narrowest first, at most max_spots, kSpotRadius leaf edges apart
  static constexpr double kSpotRadius = 8;
};

// The thin edges of the boundary leaves at the leaf level, in lattice-key order (deterministic).
std::vector<ThinEdge> find_thin_edges(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners);

ThinParts summarize_thin_parts(const std::vector<ThinEdge>& edges, const Lattice& lattice, int leaf_level,
                               int max_spots = 5);

}  // namespace hexref
