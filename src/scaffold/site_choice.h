// Where a cell without a valid centre gets its new site (lateral split, S19/S20; spec/scaffold.md "Site choice").
// The trouble is diagnosed exactly from the cell's own polytopes:
//   Star:     no point of the cell sees every own triangle front-facing, nor every one back-facing (both star
//             kernels, the cell cut by the STAR half-spaces or by all of them reversed, are empty): the surface
//             patch itself must be divided at a triangle back-facing from the site: the caller inserts that
//             triangle's pole if it lies in the cell, else the usable inner maximum in the cell nearest the
//             triangle, else star_split's point under the triangle;
//   Conflict: a star kernel and the centre kernel K(C) (radial_scaffold.h) are both non-empty but disjoint: the
//             cell is too long for its patch (measured on the real models: it reaches far out of the object, where
//             K(C) lies, while the patch wants its centre under the surface). The cell is cut just beyond its
//             patch: with u the direction from the site to K(C)'s vertex average and b the patch's farthest
//             extent along u, the new site is site + 2 (b + m) u, so its bisector is the plane at b + m across u
//             (m = 1/20, 1/10, 1/5, 2/5 of the distance to K(C)'s centre, the first that qualifies): the old cell
//             keeps its whole patch and loses the far end. A candidate also must not become the nearest site of
//             any surface vertex (a heuristic in double: it would take triangles from a neighbour); if none
//             qualifies, the caller splits laterally as for Star, at the triangle whose half-space K(C)'s vertex
//             average violates most;
//   Centre:   K(C) itself is empty or flat: the new site is the cell's vertex average.
// A new site must lie strictly inside the cell (so that the cell really is split; the C-SEP' split below is the
// exception) and differ from every site; it
// belongs to the object containing it, or, outside every object, to the split cell's object (Site::exterior).
//
// Arithmetic: exact decisions; split points are vertex averages rounded to the nearest double.
#pragma once
#include <array>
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
  int violated = -1;   // Conflict: the star half-space K(C)'s vertex average violates most (index in `star`)
  bool far_end_cut = false;  // Conflict: split_point cuts off the far end (else it is K(C)'s vertex average)
};
// For the Conflict split: `patch`, the vertices of every triangle meeting the cell; `surface`, every surface vertex
// with its squared distance to the nearest current site.
struct SplitContext {
  std::vector<Vec3> patch;
  const std::vector<std::pair<Vec3, double>>* surface = nullptr;
};
CellDiagnosis diagnose_cell(const ConvexPolytope& cell, const std::vector<QPlane>& star, const QPoint& site,
                            const SplitContext& context);

// A Star split point when no inner maximum lies in the cell: a point of the back-facing triangle `tri` inside the
// closed cell (the vertex average of the triangle clipped to it), moved into the object along the triangle's inward
// normal by 1/10, 1/20 or 1/50 of its distance to the site, the first strictly inside the cell and inside object
// `object`. False when there is none.
bool star_split(const SiteCell& cell, const QPoint& site, const std::array<Vec3, 3>& tri,
                const std::vector<SurfaceObject>& objects, int object, QPoint& out);

// A C-SEP' split point for a foreign triangle `tri` of `object` meeting the cell: the vertex average of its part
// in the closed cell moved into the object along its inward normal by 1/4, 1/10 or 1/20 of the smaller of its
// distances to the cell's site and to the nearest vertex of another object (double): a pole deep inside the object
// may stay farther from the triangle than the other object's site across a narrow gap. The point need not lie in
// the cell (the triangle may only touch its boundary); it takes the touching part from the cell's site.
bool separation_split(const SiteCell& cell, const QPoint& site, const std::array<Vec3, 3>& tri,
                      const std::vector<SurfaceObject>& objects, int object, QPoint& out);

// The object containing p (0-based), or -1 when p is outside every object: exact ray parity with symbolic
// perturbation (exact/ray_parity.h), so a point on a surface gets the side of its perturbation.
int site_region(const std::vector<SurfaceObject>& objects, const Vec3& p);

// p strictly inside the closed cell's interior (every face half-space strictly).
bool strictly_inside(const SiteCell& cell, const QPoint& p);

}  // namespace hexref::scaffold
