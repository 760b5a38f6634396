// The acceptance test A(S*) of the simplified diagram (paper S13, S18; spec/scaffold.md):
//   C-SEP': every triangle of object k meets only cells whose site belongs to object k;
//   STAR:   the triangles of object k that meet a cell are all front-facing from that cell's centre c, or all
//           back-facing: sigma det[a - c, b - c, e - c] > 0 for the outward-oriented triangles (a, b, e), one
//           sigma in {+1, -1} per cell; zero fails.
// Within a convex cell, a ray from c crosses the closed surface alternately inwards and outwards; when every
// crossing is outwards (or every one inwards) there is at most one, so STAR makes the cell's surface patch
// star-shaped from c: the paper's criterion (no radial line meets the patch twice). sigma = +1 is the patch seen
// from inside its object, -1 from outside it.
//
// Arithmetic: exact. "Meets" is decided for the closed cell: a double filter certifies the easy cases (a
// bounding-box miss, or every vertex strictly on one side of a face plane with a 1e-14 relative error margin on
// squared distances, far above their rounding), and the rest are clipped in rationals.
#pragma once
#include <cstdint>
#include <vector>

#include "core/invariant_report.h"
#include "core/surface.h"
#include "scaffold/site_diagram.h"

namespace hexref::scaffold {

struct TriangleRef {
  int object = 0;
  uint32_t triangle = 0;  // index in that object's mesh
};

// Per cell: the triangles whose closed intersection with the closed cell is not empty (object order).
struct CellContents {
  std::vector<std::vector<TriangleRef>> triangles;
  int64_t pairs_checked = 0;  // (triangle, cell) pairs that passed the bounding-box filter
  int64_t exact_clips = 0;    // of those, decided by rational clipping
};
CellContents cell_contents(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                           const std::vector<Site>& sites);

// STAR as half-spaces on the centre: for each own triangle (a, b, e) in the cell, n.c < n.a with
// n = (b - a) x (e - a). Listed per cell, for the centre choice of the radial scaffold.
std::vector<std::vector<QPlane>> star_constraints(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                                                  const std::vector<Site>& sites, const CellContents& contents);

struct AcceptanceFailure {
  int cell = 0;
  int object = 0;          // the triangle's object
  uint32_t triangle = 0;   // index in that object's mesh
  bool separation = true;  // true: C-SEP' (a foreign triangle in the cell); false: STAR
};

// At most one failure per cell (separation first, then the first own triangle whose sign differs from the first
// one's, or is zero). `centres` per cell (exact); pass an empty vector to test C-SEP' only.
std::vector<AcceptanceFailure> acceptance(const std::vector<SurfaceObject>& objects, const std::vector<Site>& sites,
                                          const CellContents& contents, const std::vector<QPoint>& centres);

// The two halves as invariant reports (pure).
InvariantReport check_site_separation(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                                      const std::vector<Site>& sites);  // I-SEP-SITES
InvariantReport check_star(const std::vector<SurfaceObject>& objects, const SiteDiagram& diagram,
                           const std::vector<Site>& sites, const std::vector<QPoint>& centres);  // I-STAR

}  // namespace hexref::scaffold
