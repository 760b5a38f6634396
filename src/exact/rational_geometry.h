// Exact rational geometry for the Voronoi scaffold: points, planes, convex polytopes clipped by half-spaces,
// convex polygons clipped the same way (paper 3.1-3.2, spec/scaffold.md). It lives with the other exact decisions;
// its namespace stays hexref::scaffold, its one client, which names QPoint and the rest unqualified.
//
// Arithmetic: exact, GMP rationals (mpq_class). Doubles enter exactly (every double is a rational). Clipping first
// tries a double filter that only answers when every point is on one side by a margin (1e-12 relative) far above
// its rounding; otherwise the signs are exact. Every sign (sign_of, orient, the clipping sides) is the project's
// Sign. to_double() is used for output, for conservative bounding boxes and that filter, never alone for a decision.
#pragma once
#include <gmpxx.h>

#include <cstdint>
#include <vector>

#include "core/sign.h"
#include "core/vec3.h"

namespace hexref::scaffold {

struct QPoint {
  mpq_class x, y, z;
};

QPoint to_q(const Vec3& p);
Vec3 to_double(const QPoint& p);  // nearest double per coordinate
QPoint operator+(const QPoint& a, const QPoint& b);
QPoint operator-(const QPoint& a, const QPoint& b);
QPoint operator*(const mpq_class& s, const QPoint& a);
mpq_class dot(const QPoint& a, const QPoint& b);
QPoint cross(const QPoint& a, const QPoint& b);
bool operator==(const QPoint& a, const QPoint& b);
bool lex_less(const QPoint& a, const QPoint& b);
Sign sign_of(const mpq_class& v);
// Sign of det[b-a, c-a, d-a] (exact); the vertex average of a list of points.
Sign orient(const QPoint& a, const QPoint& b, const QPoint& c, const QPoint& d);
QPoint vertex_average(const std::vector<QPoint>& points);

// The closed half-space n.x <= d. value(p) = n.p - d: negative inside, zero on the plane.
struct QPlane {
  QPoint n;
  mpq_class d;
  mpq_class value(const QPoint& p) const { return dot(n, p) - d; }
};
// The same planes with the other side inside (n.x >= d as n'.x <= d' with n' = -n, d' = -d).
std::vector<QPlane> reversed(const std::vector<QPlane>& planes);
// Points at least as close to a as to b: 2 x.(b-a) <= |b|^2 - |a|^2.
QPlane bisector(const QPoint& a, const QPoint& b);

// A convex polytope as a boundary: vertex coordinates and faces, each a vertex loop counter-clockwise seen from
// outside with the label of the plane that made it (>= 0: a neighbour site; -1-k: face k of the box, k = 2*axis
// + (0 low, 1 high)).
struct ConvexPolytope {
  struct Face {
    std::vector<uint32_t> loop;
    int32_t label = 0;
  };
  std::vector<QPoint> vertices;
  std::vector<Face> faces;
  bool empty() const { return faces.empty(); }
};

ConvexPolytope box_polytope(const Box3& box);
QPlane box_plane(const Box3& box, int label);  // the plane of box face label (-1..-6), outward normal
// Keeps the part with plane.value <= 0; a new face (when the plane cuts) gets `label`. A plane that leaves no
// interior empties the polytope. Throws InvariantViolated if the cut loop does not close (cannot happen for a
// convex input; checked, not assumed).
void clip(ConvexPolytope& polytope, const QPlane& plane, int32_t label);
// Exact volume (sum of tetrahedra from the first vertex).
mpq_class volume(const ConvexPolytope& polytope);

// A convex polygon clipped the same way (vertices in order; empty when nothing of the closed polygon remains).
std::vector<QPoint> clip_polygon(const std::vector<QPoint>& polygon, const QPlane& plane);

}  // namespace hexref::scaffold
