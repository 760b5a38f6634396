#include "subdivide/midpoint_subdivision.h"

#include <map>

#include "core/error.h"

namespace hexref {

void midpoint_subdivide(const PolyhedronFaces& poly, const DerivedPoints& points, std::vector<Hex>& out) {
  // Directed edge (u -> w) -> the face that traverses it.
  std::map<std::pair<uint32_t, uint32_t>, size_t> face_of_edge;
  std::map<uint32_t, std::pair<size_t, size_t>> first_use;  // vertex -> (face, position) of its first appearance
  std::vector<uint32_t> order;
  for (size_t f = 0; f < poly.faces.size(); ++f) {
    const auto& face = poly.faces[f];
    for (size_t i = 0; i < face.size(); ++i) {
      const uint32_t u = face[i], w = face[(i + 1) % face.size()];
      if (!face_of_edge.emplace(std::make_pair(u, w), f).second)
        throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: edge used twice in one direction");
      if (first_use.emplace(u, std::make_pair(f, i)).second) order.push_back(u);
    }
  }
  auto successor = [&](size_t f, uint32_t v) {
    const auto& face = poly.faces[f];
    for (size_t i = 0; i < face.size(); ++i)
      if (face[i] == v) return face[(i + 1) % face.size()];
    throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: vertex not on its face");
  };
  auto twin_face = [&](uint32_t u, uint32_t w) {
    auto it = face_of_edge.find({u, w});
    if (it == face_of_edge.end())
      throw Error(ErrorKind::InvariantViolated, "midpoint subdivision: open polyhedron");
    return it->second;
  };
  for (uint32_t v : order) {
    const auto [f_ab, pos] = first_use[v];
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
