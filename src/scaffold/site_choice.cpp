#include "scaffold/site_choice.h"

#include <algorithm>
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
    if (orient(a, cell.vertices[face.loop[1]], cell.vertices[face.loop[2]], p) >= 0) return false;
  }
  return true;
}

// The Conflict split point (site_choice.h); `fallback` when no candidate keeps the patch on the site's side.
QPoint far_end_split(const ConvexPolytope& cell, const QPoint& site, const std::vector<QPoint>& patch,
                     const QPoint& fallback) {
  std::vector<std::pair<double, uint32_t>> far;
  const Vec3 s = to_double(site);
  for (uint32_t v = 0; v < cell.vertices.size(); ++v) far.push_back({-norm(to_double(cell.vertices[v]) - s), v});
  std::sort(far.begin(), far.end());
  for (const mpq_class t : {mpq_class(9, 10), mpq_class(7, 10), mpq_class(1, 2)})
    for (size_t i = 0; i < far.size() && i < 4; ++i) {
      const QPoint e = rounded(site + t * (cell.vertices[far[i].second] - site));
      if (e == site || !strictly_inside_polytope(cell, e)) continue;
      const QPlane nearer_site = bisector(site, e);
      bool keeps = true;
      for (const QPoint& x : patch)
        if (sgn(nearer_site.value(x)) >= 0) {
          keeps = false;
          break;
        }
      if (keeps) return e;
    }
  return fallback;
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
                            const std::vector<QPoint>& patch) {
  CellDiagnosis d;
  if (star_kernel_empty(cell, star, site)) return d;
  const ConvexPolytope k = centre_kernel(cell, {}, site);
  if (solid(k)) {
    d.trouble = CellTrouble::Conflict;
    d.split_point = far_end_split(cell, site, patch, rounded(vertex_average(k.vertices)));
  } else {
    d.trouble = CellTrouble::Centre;
    d.split_point = rounded(vertex_average(cell.vertices));
  }
  return d;
}

int site_region(const std::vector<SurfaceObject>& objects, const Vec3& p) {
  for (size_t k = 0; k < objects.size(); ++k) {
    const Sign s = exact::side_of_closed_surface(objects[k].mesh, p);
    if (s == Sign::Zero) return -2;
    if (s == Sign::Negative) return static_cast<int>(k);
  }
  return -1;
}

bool strictly_inside(const SiteCell& cell, const QPoint& p) {
  for (const QPlane& q : cell.face_planes)
    if (sgn(q.value(p)) >= 0) return false;
  return true;
}

}  // namespace hexref::scaffold
