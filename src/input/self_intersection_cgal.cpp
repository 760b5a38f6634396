#include "input/self_intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>

namespace hexref {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;
}  // namespace

std::vector<TrianglePair> find_intersecting_triangles(const SurfaceMesh& input, size_t max_pairs) {
  // CGAL's self-intersection test works on a halfedge mesh; non-manifold input is rejected earlier, so
  // every triangle can be added. A triangle that CGAL refuses (orientation clash) is tested as its own
  // isolated copy so that nothing escapes the test.
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vmap;
  vmap.reserve(input.vertices.size());
  for (const Vec3& p : input.vertices) vmap.push_back(mesh.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  std::vector<int64_t> face_to_triangle;
  face_to_triangle.reserve(input.triangles.size());
  for (size_t t = 0; t < input.triangles.size(); ++t) {
    const Tri& tri = input.triangles[t];
    Face f = mesh.add_face(vmap[tri[0]], vmap[tri[1]], vmap[tri[2]]);
    if (f == Mesh::null_face()) {
      Mesh::Vertex_index a = mesh.add_vertex(mesh.point(vmap[tri[0]]));
      Mesh::Vertex_index b = mesh.add_vertex(mesh.point(vmap[tri[1]]));
      Mesh::Vertex_index c = mesh.add_vertex(mesh.point(vmap[tri[2]]));
      f = mesh.add_face(a, b, c);
    }
    if (static_cast<size_t>(f.idx()) >= face_to_triangle.size()) face_to_triangle.resize(f.idx() + 1, -1);
    face_to_triangle[f.idx()] = static_cast<int64_t>(t);
  }
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  std::vector<TrianglePair> out;
  out.reserve(pairs.size());
  for (const auto& [f, g] : pairs) {
    int64_t a = face_to_triangle[f.idx()], b = face_to_triangle[g.idx()];
    if (a > b) std::swap(a, b);
    out.push_back({a, b});
  }
  std::sort(out.begin(), out.end(), [](const TrianglePair& p, const TrianglePair& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  });
  if (out.size() > max_pairs) out.resize(max_pairs);
  return out;
}

}  // namespace hexref
