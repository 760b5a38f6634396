// Midpoint subdivision of a polyhedron whose vertices all have degree 3 (paper S20, S30, S37): one hexahedron
// per vertex v, made of v, the midpoints of its 3 edges, the centroids of its 3 faces and the centre:
//   H_v = (v, m_a, f_ab, m_b, m_c, f_ca, c, f_bc) in VTK order,
// where a, b, c are v's edges and ab, bc, ca the faces between them, ordered from the face orientation so
// that the hex is positively oriented when the polyhedron is convex enough (checked, never assumed).
// The same construction gives the 2x2x2 split of a cube, the pieces of a cut boundary cell and the radial
// scaffold of a convex cell.
// Arithmetic: combinatorial only; the caller supplies the ids of the derived points.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

struct PolyhedronFaces {
  std::vector<std::vector<uint32_t>> faces;  // vertex ids, counter-clockwise seen from outside
};

struct DerivedPoints {
  std::function<uint32_t(uint32_t a, uint32_t b)> edge_point;  // midpoint of edge (a,b), either order
  std::function<uint32_t(size_t face)> face_point;              // centroid of face `face`
  uint32_t centre = 0;
};

// Appends one hex per polyhedron vertex to `out`, in order of the vertices' first appearance.
// Throws Error(InvariantViolated) when a vertex does not have exactly 3 faces or an edge is not shared
// by exactly two faces with opposite directions.
void midpoint_subdivide(const PolyhedronFaces& polyhedron, const DerivedPoints& points, std::vector<Hex>& out);

}  // namespace hexref
