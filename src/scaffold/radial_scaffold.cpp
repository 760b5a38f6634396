#include "scaffold/radial_scaffold.h"

#include <map>
#include <utility>

#include "core/error.h"
#include "subdivide/midpoint_subdivision.h"

namespace hexref::scaffold {

namespace {


struct QLess {
  bool operator()(const QPoint& a, const QPoint& b) const { return lex_less(a, b); }
};

// Corner i of a hex: det[n0 - c, n1 - c, n2 - c] with the neighbours of core/hex_mesh.h.
Sign corner_sign(const std::vector<QPoint>& pts, const Hex& h, int i) {
  const auto& n = kCornerNeighbours[i];
  return orient(pts[h[i]], pts[h[n[0]]], pts[h[n[1]]], pts[h[n[2]]]);
}

// The kernel K(C): the cell cut by the half-space each centre corner (corner 6, neighbours f_ca, f_bc, f_ab)
// needs: (a - c).((b - a) x (d - a)) > 0, i.e. n.c < n.a with n = (b - a) x (d - a).
// The extra half-spaces the site violates go first, so that an empty kernel (a patch not star-shaped from any
// point of the cell) shows after a few clips.
ConvexPolytope kernel(const ConvexPolytope& cell, const CellHexes& hexes, const std::vector<QPlane>& extra,
                      const QPoint& site) {
  ConvexPolytope k = cell;
  std::vector<const QPlane*> order;
  for (const QPlane& p : extra)
    if (sgn(p.value(site)) >= 0) order.push_back(&p);
  for (const QPlane& p : extra)
    if (sgn(p.value(site)) < 0) order.push_back(&p);
  for (const QPlane* p : order) {
    clip(k, *p, -100);
    if (k.empty()) return k;
  }
  for (const Hex& h : hexes.hexes) {
    const QPoint& a = hexes.points[h[5]];
    const QPoint& b = hexes.points[h[7]];
    const QPoint& d = hexes.points[h[2]];
    const QPoint n = cross(b - a, d - a);
    clip(k, QPlane{n, dot(n, a)}, -100);
    if (k.empty()) break;
  }
  return k;
}

}  // namespace

const char* centre_kind_name(CentreKind kind) {
  switch (kind) {
    case CentreKind::Site: return "site";
    case CentreKind::VertexAverage: return "vertex-average";
    case CentreKind::Kernel: return "kernel";
  }
  return "unknown";
}

CellHexes radial_hexes(const ConvexPolytope& cell, const QPoint& centre) {
  CellHexes out;
  out.points = cell.vertices;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
  std::vector<uint32_t> face_point;
  for (const auto& face : cell.faces) {
    std::vector<QPoint> corners;
    for (uint32_t v : face.loop) corners.push_back(cell.vertices[v]);
    face_point.push_back(static_cast<uint32_t>(out.points.size()));
    out.points.push_back(rounded(vertex_average(corners)));
  }
  const uint32_t centre_id = static_cast<uint32_t>(out.points.size());
  out.points.push_back(centre);
  PolyhedronFaces poly;
  for (const auto& face : cell.faces) poly.faces.push_back(face.loop);
  DerivedPoints derived;
  derived.edge_point = [&](uint32_t a, uint32_t b) {
    const auto key = std::minmax(a, b);
    auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    const uint32_t id = static_cast<uint32_t>(out.points.size());
    out.points.push_back(mpq_class(1, 2) * (cell.vertices[a] + cell.vertices[b]));
    midpoint.emplace(key, id);
    return id;
  };
  derived.face_point = [&](size_t f) { return face_point[f]; };
  derived.centre = centre_id;
  midpoint_subdivide(poly, derived, out.hexes);
  return out;
}

QPoint rounded(const QPoint& p) { return to_q(to_double(p)); }

bool all_corners_positive(const CellHexes& hexes) {
  for (const Hex& h : hexes.hexes)
    for (int i = 0; i < 8; ++i)
      if (corner_sign(hexes.points, h, i) != Sign::Positive) return false;
  return true;
}

ExactScaffold radial_scaffold(const SiteDiagram& diagram, const std::vector<Site>& sites,
                              const std::vector<std::vector<QPlane>>* constraints, std::vector<int>* failed_cells,
                              bool either_side) {
  ExactScaffold s;
  std::map<QPoint, uint32_t, QLess> id_of;
  static const std::vector<QPlane> kNone;
  for (const SiteCell& cell : diagram.cells) {
    const ConvexPolytope& p = cell.polytope;
    const std::vector<QPlane>& inner = constraints ? (*constraints)[cell.site] : kNone;
    const bool reversible = either_side && !inner.empty();
    const std::vector<QPlane> outer = reversible ? reversed(inner) : std::vector<QPlane>{};  // all back-facing
    auto satisfies = [](const std::vector<QPlane>& planes, const QPoint& c) {
      for (const QPlane& q : planes)
        if (sgn(q.value(c)) >= 0) return false;
      return true;
    };
    // +1: valid with the constraints, -1: with the reversed ones, 0: invalid.
    auto view = [&](const QPoint& c, const CellHexes& h) -> int {
      if (!all_corners_positive(h)) return 0;
      if (satisfies(inner, c)) return 1;
      if (reversible && satisfies(outer, c)) return -1;
      return 0;
    };
    CentreKind kind = CentreKind::Site;
    const QPoint site = to_q(sites[cell.site].position);
    QPoint centre = site;
    CellHexes hexes = radial_hexes(p, centre);
    int seen = view(centre, hexes);
    if (!seen) {
      kind = CentreKind::VertexAverage;
      centre = rounded(vertex_average(p.vertices));
      hexes = radial_hexes(p, centre);
      seen = view(centre, hexes);
    }
    bool found = false;
    for (int pass = 0; pass < (reversible ? 2 : 1) && !seen; ++pass) {
      kind = CentreKind::Kernel;
      const ConvexPolytope k = kernel(p, hexes, pass == 0 ? inner : outer, site);
      if (k.empty() || sgn(volume(k)) <= 0) continue;
      found = true;
      const QPoint exact = vertex_average(k.vertices);
      centre = rounded(exact);
      hexes = radial_hexes(p, centre);
      seen = view(centre, hexes);
      if (!seen) {  // a thin kernel: the rounding left it
        centre = exact;
        hexes = radial_hexes(p, centre);
        seen = view(centre, hexes);
      }
    }
    if (!seen) {
      if (!failed_cells)
        throw Error(ErrorKind::ScaffoldFailed, "radial scaffold (S20): cell " + std::to_string(cell.site) +
                                                   " has no centre that keeps every hex corner positive" +
                                                   (found ? " (the kernel centre inverts a corner)" : " (empty kernel)"));
      failed_cells->push_back(cell.site);
      s.centres.push_back(centre);
      s.centre_kind.push_back(kind);
      s.centre_view.push_back(0);
      continue;
    }
    std::vector<uint32_t> global(hexes.points.size());
    for (size_t i = 0; i < hexes.points.size(); ++i) {
      auto [it, added] = id_of.emplace(hexes.points[i], static_cast<uint32_t>(s.points.size()));
      if (added) s.points.push_back(hexes.points[i]);
      global[i] = it->second;
    }
    for (const Hex& h : hexes.hexes) {
      Hex g;
      for (int i = 0; i < 8; ++i) g[i] = global[h[i]];
      s.hexes.push_back(g);
      s.cell.push_back(cell.site);
    }
    s.centres.push_back(centre);
    s.centre_kind.push_back(kind);
    s.centre_view.push_back(static_cast<int8_t>(seen));
  }
  return s;
}

ConvexPolytope centre_kernel(const ConvexPolytope& cell, const std::vector<QPlane>& extra, const QPoint& site) {
  return kernel(cell, radial_hexes(cell, site), extra, site);
}

HexMesh to_hex_mesh(const ExactScaffold& s) {
  HexMesh m;
  for (const QPoint& p : s.points) m.vertices.push_back(to_double(p));
  m.hexes = s.hexes;
  return m;
}

}  // namespace hexref::scaffold
