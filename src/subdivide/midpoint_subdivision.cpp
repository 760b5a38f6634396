#include "subdivide/midpoint_subdivision.h"

#include <vector>

#include "core/error.h"

namespace hexref {

void midpoint_subdivide(const PolyhedronFaces& poly, const DerivedPoints& points, std::vector<Hex>& out) {
  // Directed edge (u -> w) -> the face that traverses it, and each vertex's first appearance; pieces have a
  // few dozen edges, so flat lists with linear search beat maps (no allocation per entry).
  struct DirectedEdge {
    uint32_t u, w;
    size_t face;
  };
  struct FirstUse {
    uint32_t v;
    size_t face, position;
  };
  std::vector<DirectedEdge> face_of_edge;
  std::vector<FirstUse> first_use;  // in order of first appearance
  for (size_t f = 0; f < poly.faces.size(); ++f) {
    const auto& face = poly.faces[f];
    for (size_t i = 0; i < face.size(); ++i) {
      const uint32_t u = face[i], w = face[(i + 1) % face.size()];
      for (const DirectedEdge& e : face_of_edge)
        if (e.u == u && e.w == w)
          throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: edge used twice in one direction");
      face_of_edge.push_back({u, w, f});
      bool seen = false;
      for (const FirstUse& x : first_use) seen |= x.v == u;
      if (!seen) first_use.push_back({u, f, i});
    }
  }
  auto successor = [&](size_t f, uint32_t v) {
    const auto& face = poly.faces[f];
    for (size_t i = 0; i < face.size(); ++i)
      if (face[i] == v) return face[(i + 1) % face.size()];
    throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: vertex not on its face");
  };
  auto twin_face = [&](uint32_t u, uint32_t w) {
    for (const DirectedEdge& e : face_of_edge)
      if (e.u == u && e.w == w) return e.face;
    throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: open polyhedron");
  };
  for (const FirstUse& first : first_use) {
    const uint32_t v = first.v;
    const size_t f_ab = first.face, pos = first.position;
    const auto& face = poly.faces[f_ab];
    const uint32_t w = face[(pos + face.size() - 1) % face.size()];  // edge a = (v, w)
    const uint32_t u = face[(pos + 1) % face.size()];                // edge b = (v, u)
    const size_t f_bc = twin_face(u, v);
    const uint32_t x = successor(f_bc, v);                           // edge c = (v, x)
    const size_t f_ca = twin_face(x, v);
    if (twin_face(v, w) != f_ca || successor(f_ca, v) != w)
      throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: a vertex does not have degree 3");
    out.push_back(Hex{v, points.edge_point(v, w), points.face_point(f_ab), points.edge_point(v, u),
                      points.edge_point(v, x), points.face_point(f_ca), points.centre, points.face_point(f_bc)});
  }
}

}  // namespace hexref
