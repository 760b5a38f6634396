#include "scaffold/site_choice.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "exact/ray_parity.h"
#include "scaffold/radial_scaffold.h"

namespace hexref::scaffold {

namespace {

bool solid(const ConvexPolytope& p) { return !p.empty() && sgn(volume(p)) > 0; }

// The cell cut by the STAR half-spaces, those the site violates first (an empty kernel shows after a few clips).
bool star_kernel_empty(const ConvexPolytope& cell, const std::vector<QPlane>& star, const QPoint& site) {
  ConvexPolytope k = cell;
  for (int pass = 0; pass < 2; ++pass)
    for (const QPlane& q : star) {
      if ((sgn(q.value(site)) >= 0) != (pass == 0)) continue;
      clip(k, q, -100);
      if (k.empty()) return true;
    }
  return !solid(k);
}

bool strictly_inside_polytope(const ConvexPolytope& cell, const QPoint& p) {
  // Every face's plane from three of its vertices (outward by the counter-clockwise loop).
  for (const auto& face : cell.faces) {
    const QPoint& a = cell.vertices[face.loop[0]];
    if (orient(a, cell.vertices[face.loop[1]], cell.vertices[face.loop[2]], p) != Sign::Negative) return false;
  }
  return true;
}

// The Conflict split point (site_choice.h); `centre` is K(C)'s vertex average, the fallback.
QPoint conflict_split(const ConvexPolytope& cell, const QPoint& site, const QPoint& centre, const SplitContext& context,
                      bool& cut) {
  cut = false;
  const Vec3 s = to_double(site), h = to_double(centre);
  const double reach = norm(h - s);
  if (!(reach > 0)) return centre;
  const Vec3 u = (1 / reach) * (h - s);
  double extent = -HUGE_VAL;
  for (const Vec3& x : context.patch) extent = std::max(extent, dot(x - s, u));
  if (context.patch.empty()) extent = 0;
  for (double m : {0.05, 0.1, 0.2, 0.4}) {
    const double b = std::max(extent, 0.0) + m * reach;
    const Vec3 e = s + (2 * b) * u;
    const QPoint q = to_q(e);
    if (q == site || !strictly_inside_polytope(cell, q)) continue;
    bool steals = false;
    if (context.surface)
      for (const auto& [x, d2] : *context.surface) {
        const Vec3 d = x - e;
        if (dot(d, d) <= d2) {
          steals = true;
          break;
        }
      }
    if (!steals) return cut = true, q;
  }
  return centre;
}

}  // namespace

const char* cell_trouble_name(CellTrouble trouble) {
  switch (trouble) {
    case CellTrouble::Star: return "star";
    case CellTrouble::Conflict: return "conflict";
    case CellTrouble::Centre: return "centre";
  }
  return "unknown";
}

CellDiagnosis diagnose_cell(const ConvexPolytope& cell, const std::vector<QPlane>& star, const QPoint& site,
                            const SplitContext& context) {
  CellDiagnosis d;
  if (star_kernel_empty(cell, star, site) && star_kernel_empty(cell, reversed(star), site)) return d;
  const ConvexPolytope k = centre_kernel(cell, {}, site);
  if (solid(k)) {
    d.trouble = CellTrouble::Conflict;
    const QPoint h = rounded(vertex_average(k.vertices));
    d.split_point = conflict_split(cell, site, h, context, d.far_end_cut);
    double worst = 0;
    const Vec3 hd = to_double(h);
    for (size_t i = 0; i < star.size(); ++i) {
      const Vec3 n = to_double(star[i].n);
      const double excess = (dot(n, hd) - star[i].d.get_d()) / norm(n);
      if (sgn(star[i].value(h)) >= 0 && (d.violated < 0 || excess > worst)) worst = excess, d.violated = static_cast<int>(i);
    }
  } else {
    d.trouble = CellTrouble::Centre;
    d.split_point = rounded(vertex_average(cell.vertices));
  }
  return d;
}

namespace {

// The vertex average of the triangle clipped to the closed cell, moved into `object` along the triangle's inward
// normal by each depth in turn: the first point strictly inside the cell and inside the object (exact).
// `reach(on)` gives the length the depths are fractions of.
template <class Reach>
bool under_triangle(const SiteCell& cell, const std::array<Vec3, 3>& tri, const std::vector<SurfaceObject>& objects,
                    int object, std::initializer_list<double> fractions, const Reach& reach, const QPoint& avoid,
                    bool in_cell, QPoint& out) {
  std::vector<QPoint> polygon = {to_q(tri[0]), to_q(tri[1]), to_q(tri[2])};
  for (const QPlane& plane : cell.face_planes) {
    polygon = clip_polygon(polygon, plane);
    if (polygon.empty()) return false;
  }
  const Vec3 on = to_double(vertex_average(polygon));
  const Vec3 n = cross(tri[1] - tri[0], tri[2] - tri[0]);
  if (!(norm(n) > 0)) return false;
  const Vec3 inward = (-1 / norm(n)) * n;
  const double length = reach(on);
  for (double f : fractions) {
    const QPoint q = to_q(on + (f * length) * inward);
    if (q == avoid || (in_cell && !strictly_inside(cell, q))) continue;
    if (exact::side_of_closed_surface(objects[object].mesh, to_double(q)) != Sign::Negative) continue;
    out = q;
    return true;
  }
  return false;
}

}  // namespace

bool star_split(const SiteCell& cell, const QPoint& site, const std::array<Vec3, 3>& tri,
                const std::vector<SurfaceObject>& objects, int object, QPoint& out) {
  const Vec3 s = to_double(site);
  return under_triangle(cell, tri, objects, object, {0.1, 0.05, 0.02}, [&](const Vec3& on) { return norm(on - s); },
                        site, true, out);
}

bool separation_split(const SiteCell& cell, const QPoint& site, const std::array<Vec3, 3>& tri,
                      const std::vector<SurfaceObject>& objects, int object, QPoint& out) {
  const Vec3 s = to_double(site);
  auto gap = [&](const Vec3& on) {
    double best = dot(on - s, on - s);
    for (size_t k = 0; k < objects.size(); ++k)
      if (static_cast<int>(k) != object)
        for (const Vec3& v : objects[k].mesh.vertices) best = std::min(best, dot(v - on, v - on));
    return std::sqrt(best);
  };
  return under_triangle(cell, tri, objects, object, {0.25, 0.1, 0.05}, gap, site, false, out);
}

int site_region(const std::vector<SurfaceObject>& objects, const Vec3& p) {
  for (size_t k = 0; k < objects.size(); ++k) {
    if (exact::side_of_closed_surface(objects[k].mesh, p) == Sign::Negative) return static_cast<int>(k);
  }
  return -1;
}

bool strictly_inside(const SiteCell& cell, const QPoint& p) {
  for (const QPlane& q : cell.face_planes)
    if (sgn(q.value(p)) >= 0) return false;
  return true;
}

}  // namespace hexref::scaffold
