// Paper steps S2/S7: refuse input that is not a set of disjoint, closed, orientable, manifold, embedded
// triangle surfaces. Every failure is an Error whose message names the file, the component and the FILE's
// element indices (also in Error::elements()).
//
// Checks, in this order, each over all objects before the next starts:
//   NonFinite          coordinates (std::isfinite)
//   DegenerateTriangle repeated index, or exactly zero area: orient2d of the xy, yz and zx projections
//                      all exactly zero (the cross product vanishes <=> the corners are collinear)
//   OpenSurface        an edge used by one triangle
//   NonManifoldEdge    an edge used by more than two triangles
//   NonManifoldVertex  the triangles around a vertex do not form a single cycle (e.g. two cones on one tip)
//   NonOrientable      no consistent orientation (BFS of orient.h)
//   SelfIntersection   two triangles of one object meet other than in their shared vertices/edge (CGAL,
//                      exact predicates; see self_intersection.h)
//   ObjectsIntersect   triangles of two different objects meet or touch
// Arithmetic: exact throughout (integer combinatorics, exact orient2d, CGAL exact predicates).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

struct ValidationReport {
  int64_t objects = 0;
  int64_t vertices = 0;
  int64_t triangles = 0;
  int64_t edges = 0;
  std::vector<std::string> checks_passed;  // error-kind names, in the order run
};

// NonFinite .. NonOrientable: purely per object, no geometry between objects.
void validate_structure(const std::vector<SurfaceObject>& objects, ValidationReport& report);
// SelfIntersection, ObjectsIntersect. Precondition: validate_structure passed. Works on any (consistent or
// not) orientation: the triangles are handed to CGAL consistently oriented, which keeps shared edges shared.
void validate_intersections(const std::vector<SurfaceObject>& objects, ValidationReport& report);
// Both, in order.
void validate_objects(const std::vector<SurfaceObject>& objects, ValidationReport& report);

// OutsideDomain unless every vertex lies strictly inside the open box (exact double comparisons).
void check_inside_domain(const std::vector<SurfaceObject>& objects, const Box3& domain);

}  // namespace hexref
