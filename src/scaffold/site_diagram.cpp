#include "scaffold/site_diagram.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"

namespace hexref::scaffold {

namespace {

Box3 outward_bounds(const ConvexPolytope& p) {
  Box3 b{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for (const QPoint& q : p.vertices) {
    const Vec3 v = to_double(q);
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], std::nextafter(v[a], -HUGE_VAL));
      b.hi[a] = std::max(b.hi[a], std::nextafter(v[a], HUGE_VAL));
    }
  }
  return b;
}

}  // namespace

SiteDiagram site_diagram(const std::vector<Site>& sites, const Box3& box) {
  std::vector<QPoint> q;
  for (const Site& s : sites) {
    for (int a = 0; a < 3; ++a)
      if (!(s.position[a] > box.lo[a] && s.position[a] < box.hi[a]))
        throw Error(ErrorKind::InvariantViolated, "site diagram: a site is not strictly inside the box");
    q.push_back(to_q(s.position));
  }
  for (size_t i = 0; i < q.size(); ++i)
    for (size_t j = i + 1; j < q.size(); ++j)
      if (q[i] == q[j]) throw Error(ErrorKind::InvariantViolated, "site diagram: two sites coincide");
  SiteDiagram d;
  d.box = box;
  for (size_t i = 0; i < sites.size(); ++i) {
    SiteCell cell;
    cell.site = static_cast<int>(i);
    cell.polytope = box_polytope(box);
    // Nearest sites first: their bisectors cut most, so later clips touch fewer vertices.
    std::vector<size_t> order(sites.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      const double da = norm(sites[a].position - sites[i].position), db = norm(sites[b].position - sites[i].position);
      return da != db ? da < db : a < b;
    });
    double reach = HUGE_VAL;  // 2 x the cell's radius around the site: farther sites cannot cut it
    for (size_t j : order) {
      if (j == i) continue;
      if (norm(sites[j].position - sites[i].position) > reach * (1 + 1e-6)) break;
      clip(cell.polytope, bisector(q[i], q[j]), static_cast<int32_t>(j));
      double r = 0;
      for (const QPoint& v : cell.polytope.vertices) r = std::max(r, norm(to_double(v) - sites[i].position));
      reach = 2 * r;
    }
    for (const auto& face : cell.polytope.faces)
      cell.face_planes.push_back(face.label >= 0 ? bisector(q[i], q[face.label]) : box_plane(box, face.label));
    cell.bounds = outward_bounds(cell.polytope);
    d.cells.push_back(std::move(cell));
  }
  return d;
}

int64_t count_degeneracies(const SiteDiagram& diagram) {
  int64_t found = 0;
  for (const SiteCell& cell : diagram.cells) {
    const ConvexPolytope& p = cell.polytope;
    std::vector<int> faces_at(p.vertices.size(), 0);
    for (const auto& face : p.faces) {
      for (size_t i = 0; i < face.loop.size(); ++i) {
        ++faces_at[face.loop[i]];
        const QPoint& a = p.vertices[face.loop[(i + face.loop.size() - 1) % face.loop.size()]];
        const QPoint& b = p.vertices[face.loop[i]];
        const QPoint& c = p.vertices[face.loop[(i + 1) % face.loop.size()]];
        if (cross(b - a, c - b) == QPoint{0, 0, 0}) ++found;
      }
    }
    for (int n : faces_at) found += n != 3;
  }
  return found;
}

}  // namespace hexref::scaffold
