// Pillowing (Mitchell & Tautges 1995; issue 21, spec/pillowing.md), beyond the paper: after the final split,
// every interface vertex gets a copy on each side of its interface; the hexes of each side take the copy in its
// place, and one layer of hexes joins each interface quad to its copies on either side. The interface keeps its
// quads, its vertices and so its topology, creases stay chains of interface edges, and every hex at an interface
// vertex is then a layer hex whose third edge there leaves the interface instead of running nearly tangent to it
// (the cut cells' worst corners). The copies are free volume vertices for the smoothing and the optimisation.
//
// Placement: a copy starts at its vertex moved along the vertex normal (the sum of its quads' normals; inwards
// for the inside copy) by a fraction alpha (0.5) of the distance to the mean centre of its side's hexes around it; where a hex it touches is not certified valid (exact/hex_validity.h, the move gate's
// predicate) alpha halves for that hex's copies, at most `halvings` times. When some hex stays invalid the mesh
// is left as it was (stats.applied false, with the reason).
//
// Arithmetic: combinatorial; positions floating point, validity exact. Deterministic: copies are numbered in the
// order of the interface vertices' ids, inside before outside, layer hexes in the interface quads' order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

struct PillowOptions {
  bool enabled = false;
  double alpha = 0.5;  // the copies' first offset: this fraction of the distance to their side's hex centres
  int halvings = 8;    // at most this many halvings of alpha where a hex is not certified valid
  bool inside = true, outside = true;  // the sides of each interface that get a layer
};

struct PillowStats {
  bool applied = false;
  std::string not_applied_because;  // empty when applied (or not asked)
  int64_t interface_vertices = 0, copies = 0, layer_hexes = 0;
  int64_t halvings = 0;             // copies whose alpha was halved at least once
  double smallest_alpha = 0;
};

// parent_region[k]: the region just outside object k (region k+1). A mesh with hanging nodes is left as it is.
void pillow_interfaces(HexMesh& mesh, const std::vector<int>& parent_region, const PillowOptions& options,
                       PillowStats& stats);

}  // namespace hexref
