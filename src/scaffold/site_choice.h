// Where a cell without a valid centre gets its new site (lateral split, S19/S20; spec/scaffold.md "Site choice").
// The trouble is diagnosed exactly from the cell's own polytopes:
//   Star:     no point of the cell sees every own triangle front-facing (the star kernel, the cell cut by the STAR
//             half-spaces, is empty): the surface patch itself must be divided; the caller inserts the pole of a
//             back-facing triangle;
//   Conflict: the star kernel and the centre kernel K(C) (radial_scaffold.h) are both non-empty but disjoint: the
//             cell is too long for its patch (measured on the real models: it reaches far out of the object, where
//             K(C) lies, while the patch wants its centre under the surface). The far end is cut off: the new site
//             is the point at 9/10, 7/10 or 1/2 of the way from the site to a cell vertex (farthest vertices
//             first) such that every patch vertex stays strictly nearer the old site, so the old cell keeps its
//             whole patch and shrinks towards it (the new cell takes none of it); if there is none, K(C)'s vertex
//             average;
//   Centre:   K(C) itself is empty or flat: the new site is the cell's vertex average.
// A new site must lie strictly inside the cell (so that the cell really is split), differ from every site, and
// lie strictly inside one object or strictly outside every object (site_region).
//
// Arithmetic: exact decisions; split points are vertex averages rounded to the nearest double.
#pragma once
#include <cstdint>
#include <vector>

#include "core/surface.h"
#include "scaffold/site_diagram.h"

namespace hexref::scaffold {

enum class CellTrouble : int8_t { Star, Conflict, Centre };
const char* cell_trouble_name(CellTrouble trouble);

struct CellDiagnosis {
  CellTrouble trouble = CellTrouble::Star;
  QPoint split_point;  // Conflict and Centre: the proposed new site (rounded to doubles)
};
// `patch`: the vertices of every triangle meeting the cell (a Conflict split keeps them all on the site's side).
CellDiagnosis diagnose_cell(const ConvexPolytope& cell, const std::vector<QPlane>& star, const QPoint& site,
                            const std::vector<QPoint>& patch);

// The object strictly containing p (0-based), -1 when p is strictly outside every object, -2 when p lies on a
// surface (exact parity).
int site_region(const std::vector<SurfaceObject>& objects, const Vec3& p);

// p strictly inside the closed cell's interior (every face half-space strictly).
bool strictly_inside(const SiteCell& cell, const QPoint& p);

}  // namespace hexref::scaffold
