// Paper step S6 "normal flipping": repairs that are made and reported, never refused.
//
// Convention [REF-defined]: hexref orients EVERY object outward (positive signed volume), whatever its
// nesting depth. Each object is its own closed surface; regions are defined by containment (a point
// belongs to the innermost object containing it), so no object needs inward normals. The nesting depth
// is reported so that modes that refuse nesting can do so.
//
// Arithmetic: (a) is combinatorial; (b) uses the exact ray parity of exact/ray_parity.h; (c) the sign of
// the exact rational signed volume. A flip swaps a triangle's last two corners (the first is kept), so
// flipping twice restores the triangle exactly.
#pragma once
#include <cstdint>
#include <vector>

#include "core/surface.h"

namespace hexref {

struct OrientationReport {
  int64_t triangles_flipped_for_consistency = 0;  // step (a)
  bool flipped_globally = false;                  // step (c): the whole object was inside out
  int nesting_depth = 0;                          // step (b): number of other objects containing it
  double signed_volume = 0;                       // after orientation (> 0), for reports
};

void flip_triangle(Tri& t);

// Step (a) as a decision: for each triangle, 1 if it must be flipped so that every edge is used once in
// each direction. BFS over edge adjacency, seeded at each not yet reached triangle in index order (so the
// first triangle is never flipped). Throws NonOrientable naming the object, the edge and the two
// triangles whose orientations conflict; throws InvariantViolated when an edge is not used by exactly two
// triangles (validate_structure rejects that first).
std::vector<uint8_t> consistency_flips(const SurfaceObject& object);

// Step (a) applied: returns the number of triangles flipped.
int64_t make_consistent(SurfaceObject& object);

// Step (b): depth[i] = number of objects j != i whose closed surface contains the first vertex of object i.
// Precondition: pairwise disjoint surfaces (then any vertex of i gives the same answer).
std::vector<int> nesting_depths(const std::vector<SurfaceObject>& objects);

// (a), (b), then (c): flip whole objects whose exact signed volume is negative. Throws InvariantViolated
// if a signed volume is exactly zero (impossible for a valid embedded closed surface).
std::vector<OrientationReport> orient_objects(std::vector<SurfaceObject>& objects);

// Step (d), after orientation: the object in a canonical form that depends only on its oriented geometry.
// Each triangle's corners are rotated so that the lexicographically smallest position comes first
// (orientation kept), the triangles are sorted by their corner positions, and the vertices are renumbered in
// order of first use (source_triangle and source_vertex follow). A repaired object then has the same
// triangles, corner sequences and vertex numbers as the original whatever the input's starting corners, flips,
// triangle order and vertex order, so every later floating-point computation (cut points, normals,
// centroids, the scaffold's samples) gives the same bits (spec/input.md, Orientation independence).
// Ties (impossible after validation: coincident corners are degenerate, duplicate faces non-manifold) keep
// the input order.
void canonicalise(SurfaceObject& object);

}  // namespace hexref
