#include "scaffold/site_acceptance.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hexref::scaffold {

namespace {

// Sign of the face plane's value at x when certain in double, 0 when not certain (or exactly on a box plane).
int certified_side(const SiteCell& cell, size_t face, const std::vector<Site>& sites, const Box3& box_of_labels,
                   const Vec3& x) {
  const int32_t label = cell.polytope.faces[face].label;
  if (label < 0) {
    const int k = -1 - label, axis = k / 2;
    const double bound = k % 2 ? box_of_labels.hi[axis] : box_of_labels.lo[axis];
    const double v = k % 2 ? x[axis] - bound : bound - x[axis];  // exact comparison of doubles
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  }
  const Vec3 a = x - sites[cell.site].position, b = x - sites[label].position;
  const double da = dot(a, a), db = dot(b, b);
  if (std::fabs(da - db) <= 1e-14 * (da + db)) return 0;
  return da > db ? 1 : -1;
}

bool boxes_apart(const Box3& a, const Box3& b) {
  for (int i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return true;
  return false;
}

struct MeetTester {
  const std::vector<Site>& sites;
  Box3 box;
  int64_t pairs = 0, exact = 0;

  bool meets(const SiteCell& cell, const std::array<Vec3, 3>& tri, const Box3& tri_box) {
    if (boxes_apart(cell.bounds, tri_box)) return false;
    ++pairs;
    bool surely_inside = true;
    for (size_t f = 0; f < cell.polytope.faces.size(); ++f) {
      int outside = 0;
      for (const Vec3& v : tri) {
        const int s = certified_side(cell, f, sites, box, v);
        outside += s > 0;
        surely_inside &= s < 0;
      }
      if (outside == 3) return false;
    }
    if (surely_inside) return true;
    ++exact;
    std::vector<QPoint> polygon = {to_q(tri[0]), to_q(tri[1]), to_q(tri[2])};
    for (const QPlane& plane : cell.face_planes) {
      polygon = clip_polygon(polygon, plane);
      if (polygon.empty()) return false;
    }
    return true;
  }
};

// The triangles of object `own` in `in_cell` that break STAR from `centre`: zero orientation, or a sign other than
// the first nonzero one's (all front-facing or all back-facing is accepted).
std::vector<const TriangleRef*> star_breakers(const std::vector<SurfaceObject>& objects, int own,
                                              const std::vector<TriangleRef>& in_cell, const QPoint& centre, bool first_only) {
  std::vector<const TriangleRef*> out;
  Sign sigma = Sign::Zero;
  for (const TriangleRef& r : in_cell) {
    if (r.object != own) continue;
    const SurfaceMesh& m = objects[r.object].mesh;
    const Tri& t = m.triangles[r.triangle];
    const Sign s = orient(centre, to_q(m.vertices[t[0]]), to_q(m.vertices[t[1]]), to_q(m.vertices[t[2]]));
    if (sigma == Sign::Zero && s != Sign::Zero) sigma = s;
    if (s == Sign::Zero || s != sigma) {
      out.push_back(&r);
      if (first_only) break;
    }
  }
  return out;
}

}  // namespace

CellContents cell_contents(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                           const std::vector<Site>& sites) {
  CellContents out;
  out.triangles.resize(diagram.cells.size());
  MeetTester tester{sites, diagram.box};
  for (size_t k = 0; k < objects.size(); ++k) {
    const SurfaceMesh& mesh = objects[k].mesh;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const Tri& ids = mesh.triangles[t];
      const std::array<Vec3, 3> tri = {mesh.vertices[ids[0]], mesh.vertices[ids[1]], mesh.vertices[ids[2]]};
      Box3 tri_box{tri[0], tri[0]};
      for (const Vec3& v : tri)
        for (int a = 0; a < 3; ++a) tri_box.lo[a] = std::min(tri_box.lo[a], v[a]), tri_box.hi[a] = std::max(tri_box.hi[a], v[a]);
      for (size_t c = 0; c < diagram.cells.size(); ++c)
        if (tester.meets(diagram.cells[c], tri, tri_box)) out.triangles[c].push_back({static_cast<int>(k), t});
    }
  }
  out.pairs_checked = tester.pairs;
  out.exact_clips = tester.exact;
  return out;
}

std::vector<std::vector<QPlane>> star_constraints(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                                                  const std::vector<Site>& sites, const CellContents& contents) {
  std::vector<std::vector<QPlane>> out(diagram.cells.size());
  for (size_t c = 0; c < diagram.cells.size(); ++c)
    for (const TriangleRef& r : contents.triangles[c]) {
      if (r.object != sites[diagram.cells[c].site].object) continue;
      const SurfaceMesh& m = objects[r.object].mesh;
      const Tri& t = m.triangles[r.triangle];
      const QPoint a = to_q(m.vertices[t[0]]), b = to_q(m.vertices[t[1]]), e = to_q(m.vertices[t[2]]);
      const QPoint n = cross(b - a, e - a);
      out[c].push_back({n, dot(n, a)});
    }
  return out;
}


std::vector<AcceptanceFailure> acceptance(const std::vector<SurfaceObject>& objects, const std::vector<Site>& sites,
                                          const CellContents& contents, const std::vector<QPoint>& centres) {
  std::vector<AcceptanceFailure> out;
  for (size_t c = 0; c < contents.triangles.size(); ++c) {
    const int own = sites[c].object;
    const TriangleRef* foreign = nullptr;
    for (const TriangleRef& r : contents.triangles[c])
      if (r.object != own && !foreign) foreign = &r;
    if (foreign) {
      out.push_back({static_cast<int>(c), foreign->object, foreign->triangle, true});
      continue;
    }
    if (centres.empty()) continue;
    const auto breakers = star_breakers(objects, own, contents.triangles[c], centres[c], true);
    if (!breakers.empty()) out.push_back({static_cast<int>(c), breakers[0]->object, breakers[0]->triangle, false});
  }
  return out;
}

InvariantReport check_site_separation(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                                      const std::vector<Site>& sites) {
  InvariantReport r;
  r.id = "I-SEP-SITES";
  r.description = "every triangle of object k meets only cells of object k's sites (exact, closed cells)";
  const CellContents contents = cell_contents(objects, diagram, sites);
  r.checked = contents.pairs_checked;
  for (const AcceptanceFailure& f : acceptance(objects, sites, contents, {}))
    r.add_violation(f.cell, "cell " + std::to_string(f.cell) + " (object " + std::to_string(sites[f.cell].object + 1) +
                                ") meets triangle " + std::to_string(f.triangle) + " of object " + std::to_string(f.object + 1));
  return r;
}

InvariantReport check_star(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                           const std::vector<Site>& sites, const std::vector<QPoint>& centres) {
  InvariantReport r;
  r.id = "I-STAR";
  r.description =
      "the own triangles meeting a cell are all front-facing or all back-facing from the cell centre (exact): no radial line meets the patch twice";
  const CellContents contents = cell_contents(objects, diagram, sites);
  r.checked = contents.pairs_checked;
  for (size_t c = 0; c < contents.triangles.size(); ++c)
    for (const TriangleRef* t : star_breakers(objects, sites[c].object, contents.triangles[c], centres[c], false))
      r.add_violation(static_cast<int64_t>(c), "cell " + std::to_string(c) + ": triangle " + std::to_string(t->triangle) +
                                                   " of object " + std::to_string(t->object + 1) +
                                                   " faces the centre otherwise than the cell's first triangle (or is flat from it)");
  return r;
}

}  // namespace hexref::scaffold
