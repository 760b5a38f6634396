// The simplified diagram (paper S13, spec/scaffold.md): the ordinary Voronoi diagram of a few sites S*, each
// inside one object, clipped to the box. Every cell is convex, contains its site strictly, and its faces are
// labelled by the neighbouring site or box face that made them, so that shared faces are found by label.
//
// Arithmetic: exact (rational clipping, exact/rational_geometry.h). Site positions are doubles, taken exactly.
#pragma once
#include <cstdint>
#include <vector>

#include "exact/rational_geometry.h"

namespace hexref::scaffold {

struct Site {
  Vec3 position;
  int object = 0;  // 0-based
  // Outside every object (a split site for a cell reaching out of its object, site_choice.h), labelled with the
  // object of the cell it split. False: inside `object` (exact parity, exact/ray_parity.h).
  bool exterior = false;
};

struct SiteCell {
  int site = 0;
  ConvexPolytope polytope;
  std::vector<QPlane> face_planes;  // per polytope face: the half-space that made it
  Box3 bounds;                      // rounded outwards: contains the exact cell
};

struct SiteDiagram {
  Box3 box;
  std::vector<SiteCell> cells;  // one per site, in site order
};

// Throws InvariantViolated when a site lies outside the box or two sites coincide (the caller never makes one).
SiteDiagram site_diagram(const std::vector<Site>& sites, const Box3& box);

// Degeneracies that the radial scaffold cannot take (S20): a cell vertex on more than 3 faces, or a face corner
// where the face is straight (180 degrees). Returns the number found (0: simple polytopes only).
int64_t count_degeneracies(const SiteDiagram& diagram);

}  // namespace hexref::scaffold
