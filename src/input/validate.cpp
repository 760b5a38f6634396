#include "input/validate.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "core/error.h"
#include "exact/predicates.h"
#include "input/edge_table.h"
#include "input/orient.h"
#include "input/self_intersection.h"

namespace hexref {
namespace {

// Error::elements() holds the file indices the message names, in the order it names them.
std::string where(const SurfaceObject& o) { return o.file + ", component " + std::to_string(o.component); }
int64_t file_triangle(const SurfaceObject& o, size_t t) {
  return o.source_triangle.empty() ? static_cast<int64_t>(t) : o.source_triangle[t];
}
int64_t file_vertex(const SurfaceObject& o, uint32_t v) { return o.source_vertex.empty() ? v : o.source_vertex[v]; }
std::string str(int64_t i) { return std::to_string(i); }
std::string coord(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string edge_str(int64_t a, int64_t b) {
  std::string s = "(";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "(" + std::string
  s += str(a);
  s += ", ";
  s += str(b);
  s += ")";
  return s;
}

void check_finite(const SurfaceObject& o) {
  for (uint32_t v = 0; v < o.mesh.vertices.size(); ++v)
    if (!is_finite(o.mesh.vertices[v]))
      throw Error(ErrorKind::NonFinite, where(o) + ": vertex " + str(file_vertex(o, v)) + " has a non-finite coordinate",
                  o.file, {file_vertex(o, v)});
}

void check_degenerate(const SurfaceObject& o) {
  for (size_t t = 0; t < o.mesh.triangles.size(); ++t) {
    const Tri& tri = o.mesh.triangles[t];
    const int64_t ft = file_triangle(o, t), a = file_vertex(o, tri[0]), b = file_vertex(o, tri[1]),
                  c = file_vertex(o, tri[2]);
    const std::string name = where(o) + ": triangle " + str(ft) + " (vertices " + str(a) + ", " + str(b) + ", " +
                             str(c) + ")";
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      throw Error(ErrorKind::DegenerateTriangle, name + " repeats a vertex", o.file, {ft, a, b, c});
    const Vec3 &p = o.mesh.vertices[tri[0]], &q = o.mesh.vertices[tri[1]], &r = o.mesh.vertices[tri[2]];
    if (exact::orient2d_projected(p, q, r, 0, 1) == Sign::Zero && exact::orient2d_projected(p, q, r, 1, 2) == Sign::Zero &&
        exact::orient2d_projected(p, q, r, 2, 0) == Sign::Zero)
      throw Error(ErrorKind::DegenerateTriangle, name + " has exactly zero area (collinear corners)", o.file,
                  {ft, a, b, c});
  }
}

void check_open_edges(const SurfaceObject& o, const EdgeTable& edges) {
  for (size_t g = 0; g < edges.edge_count(); ++g) {
    if (edges.uses_of(g) != 1) continue;
    const EdgeUse& e = edges.use(g, 0);
    const int64_t ft = file_triangle(o, e.triangle), a = file_vertex(o, e.lo), b = file_vertex(o, e.hi);
    throw Error(ErrorKind::OpenSurface,
                where(o) + ": surface is open: triangle " + str(ft) + " has edge " + edge_str(a, b) +
                    " that no other triangle uses",
                o.file, {ft, a, b});
  }
}

void check_manifold_edges(const SurfaceObject& o, const EdgeTable& edges) {
  for (size_t g = 0; g < edges.edge_count(); ++g) {
    if (edges.uses_of(g) <= 2) continue;
    const EdgeUse& e = edges.use(g, 0);
    std::vector<int64_t> elements{file_vertex(o, e.lo), file_vertex(o, e.hi)};
    std::string list;
    for (size_t k = 0; k < edges.uses_of(g); ++k) {
      elements.push_back(file_triangle(o, edges.use(g, k).triangle));
      if (k) list += ", ";
      list += str(elements.back());
    }
    std::string message = where(o) + ": edge " + edge_str(elements[0], elements[1]) + " is used by " +
                          str(edges.uses_of(g)) + " triangles (" + list + "); a manifold edge has two";
    throw Error(ErrorKind::NonManifoldEdge, std::move(message), o.file, std::move(elements));
  }
}

// Number of separate cycles formed by the link edges (the opposite edges of the triangles around a vertex).
// Precondition: edge-manifold, so each link vertex ends exactly two link edges.
int link_cycles(const std::vector<std::pair<uint32_t, uint32_t>>& link) {
  std::vector<std::pair<uint32_t, uint32_t>> ends;  // (link vertex, link edge)
  for (uint32_t e = 0; e < link.size(); ++e) {
    ends.push_back({link[e].first, e});
    ends.push_back({link[e].second, e});
  }
  std::sort(ends.begin(), ends.end());
  auto other_edge_at = [&](uint32_t y, uint32_t e) -> int64_t {
    const auto [lo, hi] = std::equal_range(ends.begin(), ends.end(), std::make_pair(y, 0u),
                                           [](const auto& p, const auto& q) { return p.first < q.first; });
    if (hi - lo != 2) return -1;
    return lo->second == e ? (lo + 1)->second : lo->second;
  };
  std::vector<bool> seen(link.size(), false);
  int cycles = 0;
  for (uint32_t start = 0; start < link.size(); ++start) {
    if (seen[start]) continue;
    ++cycles;
    uint32_t e = start, y = link[start].second;
    seen[e] = true;
    for (;;) {
      const int64_t next = other_edge_at(y, e);
      if (next < 0) return -1;  // not a cycle at all
      if (seen[next]) break;
      seen[next] = true;
      e = static_cast<uint32_t>(next);
      y = link[e].first == y ? link[e].second : link[e].first;
    }
  }
  return cycles;
}

void check_manifold_vertices(const SurfaceObject& o) {
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> links(o.mesh.vertices.size());
  for (const Tri& t : o.mesh.triangles)
    for (int k = 0; k < 3; ++k) links[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (uint32_t v = 0; v < links.size(); ++v) {
    if (links[v].empty()) continue;
    const int cycles = link_cycles(links[v]);
    if (cycles == 1) continue;
    const int64_t fv = file_vertex(o, v);
    throw Error(ErrorKind::NonManifoldVertex,
                where(o) + ": vertex " + str(fv) + " is non-manifold: its " + str(links[v].size()) +
                    " triangles form " + (cycles < 0 ? std::string("no closed fan") : str(cycles) + " separate fans"),
                o.file, {fv});
  }
}

// The object's mesh with consistent orientation, so that CGAL keeps shared edges shared.
SurfaceMesh consistently_oriented(const SurfaceObject& o) {
  SurfaceObject copy = o;
  make_consistent(copy);
  return std::move(copy.mesh);
}

void check_self_intersection(const SurfaceObject& o) {
  const std::vector<TrianglePair> pairs = find_intersecting_triangles(consistently_oriented(o), 1);
  if (pairs.empty()) return;
  const int64_t a = file_triangle(o, pairs[0].a), b = file_triangle(o, pairs[0].b);
  throw Error(ErrorKind::SelfIntersection,
              where(o) + ": surface intersects itself: triangles " + str(a) + " and " + str(b) + " meet", o.file,
              {a, b});
}

void check_objects_disjoint(const std::vector<SurfaceObject>& objects) {
  SurfaceMesh all;
  std::vector<size_t> first_triangle;  // of each object in `all`
  for (const SurfaceObject& o : objects) {
    const SurfaceMesh m = consistently_oriented(o);
    const uint32_t offset = static_cast<uint32_t>(all.vertices.size());
    first_triangle.push_back(all.triangles.size());
    all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const Tri& t : m.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  auto object_of = [&](int64_t t) {
    return static_cast<size_t>(std::upper_bound(first_triangle.begin(), first_triangle.end(), static_cast<size_t>(t)) -
                               first_triangle.begin() - 1);
  };
  for (const TrianglePair& p : find_intersecting_triangles(all, SIZE_MAX)) {
    const size_t i = object_of(p.a), j = object_of(p.b);
    if (i == j) continue;  // cannot happen after check_self_intersection; kept for safety
    const SurfaceObject &oi = objects[i], &oj = objects[j];
    const int64_t a = file_triangle(oi, p.a - first_triangle[i]), b = file_triangle(oj, p.b - first_triangle[j]);
    throw Error(ErrorKind::ObjectsIntersect,
                "objects intersect: " + where(oi) + " triangle " + str(a) + " meets " + where(oj) + " triangle " +
                    str(b),
                oi.file, {a, b});
  }
}

template <typename Check>
void for_each_object(const std::vector<SurfaceObject>& objects, ValidationReport& report, ErrorKind kind, Check check) {
  for (const SurfaceObject& o : objects) check(o);
  report.checks_passed.push_back(error_kind_name(kind));
}

}  // namespace

void validate_structure(const std::vector<SurfaceObject>& objects, ValidationReport& report) {
  report = {};
  report.objects = static_cast<int64_t>(objects.size());
  for_each_object(objects, report, ErrorKind::NonFinite, check_finite);
  for_each_object(objects, report, ErrorKind::DegenerateTriangle, check_degenerate);
  std::vector<EdgeTable> edges;
  for (const SurfaceObject& o : objects) edges.push_back(build_edge_table(o.mesh));
  for (size_t i = 0; i < objects.size(); ++i) check_open_edges(objects[i], edges[i]);
  report.checks_passed.push_back(error_kind_name(ErrorKind::OpenSurface));
  for (size_t i = 0; i < objects.size(); ++i) check_manifold_edges(objects[i], edges[i]);
  report.checks_passed.push_back(error_kind_name(ErrorKind::NonManifoldEdge));
  for_each_object(objects, report, ErrorKind::NonManifoldVertex, check_manifold_vertices);
  for_each_object(objects, report, ErrorKind::NonOrientable, [](const SurfaceObject& o) { consistency_flips(o); });
  for (size_t i = 0; i < objects.size(); ++i) {
    report.vertices += static_cast<int64_t>(objects[i].mesh.vertices.size());
    report.triangles += static_cast<int64_t>(objects[i].mesh.triangles.size());
    report.edges += static_cast<int64_t>(edges[i].edge_count());
  }
}

void validate_intersections(const std::vector<SurfaceObject>& objects, ValidationReport& report) {
  for_each_object(objects, report, ErrorKind::SelfIntersection, check_self_intersection);
  if (objects.size() > 1) check_objects_disjoint(objects);
  report.checks_passed.push_back(error_kind_name(ErrorKind::ObjectsIntersect));
}

void validate_objects(const std::vector<SurfaceObject>& objects, ValidationReport& report) {
  validate_structure(objects, report);
  validate_intersections(objects, report);
}

void check_inside_domain(const std::vector<SurfaceObject>& objects, const Box3& domain) {
  for (const SurfaceObject& o : objects)
    for (uint32_t v = 0; v < o.mesh.vertices.size(); ++v) {
      const Vec3& p = o.mesh.vertices[v];
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside = inside && domain.lo[k] < p[k] && p[k] < domain.hi[k];
      if (inside) continue;
      const int64_t fv = file_vertex(o, v);
      throw Error(ErrorKind::OutsideDomain,
                  where(o) + ": vertex " + str(fv) + " (" + coord(p.x) + ", " + coord(p.y) + ", " + coord(p.z) + ") is not strictly inside the domain",
                  o.file, {fv});
    }
}

}  // namespace hexref
