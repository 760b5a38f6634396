#include "exact/point_triangle_distance.h"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>

#include "exact/filtered_number.h"

namespace hexref::exact {
namespace {

thread_local long long exact_evaluations = 0;

template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
V3<T> lift(const Vec3& v) {
  return {T{v.x}, T{v.y}, T{v.z}};  // braces: clang 14 has no parenthesised aggregate init
}
template <class T>
V3<T> sub(const V3<T>& a, const V3<T>& b) {
  return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)};
}
template <class T>
T dotv(const V3<T>& a, const V3<T>& b) {
  return T(T(a.x * b.x) + T(a.y * b.y)) + T(a.z * b.z);
}
template <class T>
V3<T> crossv(const V3<T>& a, const V3<T>& b) {
  return {T(T(a.y * b.z) - T(a.z * b.y)), T(T(a.z * b.x) - T(a.x * b.z)), T(T(a.x * b.y) - T(a.y * b.x))};
}

// The quantities whose signs decide the comparison. Inputs: p, the triangle corners x, y, z (in the order
// the quantity needs), w. Each is written once and evaluated both as FilteredNumber and as mpq_class.
struct VertexValue {  // |p-x|^2 - w^2
  template <class T>
  T operator()(const V3<T>& p, const V3<T>& x, const V3<T>&, const V3<T>&, const T& w) const {
    const V3<T> d = sub(p, x);
    return T(dotv(d, d) - T(w * w));
  }
};
struct EdgeParameter {  // (p-x).(y-x) > 0: the projection of p on line xy is beyond x towards y
  template <class T>
  T operator()(const V3<T>& p, const V3<T>& x, const V3<T>& y, const V3<T>&, const T&) const {
    return dotv(sub(p, x), sub(y, x));
  }
};
struct EdgeValue {  // |(p-x)x(y-x)|^2 - w^2 |y-x|^2 = |y-x|^2 (dist^2(p, line xy) - w^2)
  template <class T>
  T operator()(const V3<T>& p, const V3<T>& x, const V3<T>& y, const V3<T>&, const T& w) const {
    const V3<T> e = sub(y, x);
    const V3<T> m = crossv(sub(p, x), e);
    return T(dotv(m, m) - T(T(w * w) * dotv(e, e)));
  }
};
struct FaceSide {  // n.((y-x)x(p-x)) with n = (y-x)x(z-x): > 0 when p projects to the inner side of edge xy
  template <class T>
  T operator()(const V3<T>& p, const V3<T>& x, const V3<T>& y, const V3<T>& z, const T&) const {
    const V3<T> e = sub(y, x);
    return dotv(crossv(e, sub(z, x)), crossv(e, sub(p, x)));
  }
};
struct FaceValue {  // (n.(p-x))^2 - w^2 |n|^2 = |n|^2 (dist^2(p, plane) - w^2)
  template <class T>
  T operator()(const V3<T>& p, const V3<T>& x, const V3<T>& y, const V3<T>& z, const T& w) const {
    const V3<T> n = crossv(sub(y, x), sub(z, x));
    const T h = dotv(n, sub(p, x));
    return T(T(h * h) - T(T(w * w) * dotv(n, n)));
  }
};

template <class Q>
Sign decide(const Q& q, const Vec3& p, const Vec3& x, const Vec3& y, const Vec3& z, double w) {
  using F = FilteredNumber;
  Sign s;
  if (certified_sign(q(lift<F>(p), lift<F>(x), lift<F>(y), lift<F>(z), F{w, 0}), s)) return s;
  ++exact_evaluations;
  const mpq_class r = q(lift<mpq_class>(p), lift<mpq_class>(x), lift<mpq_class>(y), lift<mpq_class>(z), mpq_class(w));
  return sign_of_int(sgn(r));
}

Sign min_sign(Sign a, Sign b) { return static_cast<int>(a) < static_cast<int>(b) ? a : b; }

}  // namespace

Sign compare_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double w) {
  const Vec3 v[3] = {a, b, c};
  Sign best = Sign::Positive;
  for (int i = 0; i < 3; ++i) {
    best = min_sign(best, decide(VertexValue{}, p, v[i], v[i], v[i], w));
    if (best == Sign::Negative) return best;
  }
  for (int i = 0; i < 3; ++i) {
    const Vec3& x = v[i];
    const Vec3& y = v[(i + 1) % 3];
    if (decide(EdgeParameter{}, p, x, y, y, w) != Sign::Positive) continue;
    if (decide(EdgeParameter{}, p, y, x, x, w) != Sign::Positive) continue;
    best = min_sign(best, decide(EdgeValue{}, p, x, y, y, w));
    if (best == Sign::Negative) return best;
  }
  for (int i = 0; i < 3; ++i)
    if (decide(FaceSide{}, p, v[i], v[(i + 1) % 3], v[(i + 2) % 3], w) != Sign::Positive) return best;
  return min_sign(best, decide(FaceValue{}, p, a, b, c, w));
}

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  if (!(len2 > 0)) return a;
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

namespace {
// The corners in lexicographic order: the unsigned distance and closest point do not depend on the
// orientation, so evaluating them on this one ordering gives the same bits for every order of the corners.
std::array<Vec3, 3> sorted_corners(const Vec3& a, const Vec3& b, const Vec3& c) {
  std::array<Vec3, 3> v = {a, b, c};
  if (lex_less(v[1], v[0])) std::swap(v[0], v[1]);
  if (lex_less(v[2], v[1])) std::swap(v[1], v[2]);
  if (lex_less(v[1], v[0])) std::swap(v[0], v[1]);
  return v;
}

Vec3 closest_point_sorted(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Interior: the plane projection when it falls inside (signs of the sub-triangle normals along n);
  // otherwise the nearest of the three edges. Each candidate is a point of the triangle, so rounding can
  // only cost accuracy near region borders, never pick a far point; degenerate triangles fall to the edges.
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  if (nn > 0 && std::isfinite(nn)) {
    const Vec3 pa = a - p, pb = b - p, pc = c - p;
    if (dot(cross(pa, pb), n) >= 0 && dot(cross(pb, pc), n) >= 0 && dot(cross(pc, pa), n) >= 0)
      return p + (dot(pa, n) / nn) * n;
  }
  const Vec3 q[3] = {closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (dot(p - q[i], p - q[i]) < dot(p - q[k], p - q[k])) k = i;
  return q[k];
}
}  // namespace

Vec3 closest_point(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const std::array<Vec3, 3> v = sorted_corners(a, b, c);
  return closest_point_sorted(p, v[0], v[1], v[2]);
}

namespace {
// Distances from the formulas |n.(p-a)|^2/|n|^2 and |(p-x)xe|^2/|e|^2 rather than from a constructed
// closest point: their rounding error is relative to the triangle's size, not to |p|, so nearby points keep
// full relative accuracy.
double segment_squared_distance(const Vec3& p, const Vec3& x, const Vec3& y) {
  const Vec3 e = y - x, px = p - x;
  const double ee = dot(e, e), t = dot(px, e);
  if (!(ee > 0) || t <= 0) return dot(px, px);
  if (t >= ee) return dot(p - y, p - y);
  const Vec3 m = cross(px, e);
  return dot(m, m) / ee;
}
}  // namespace

double squared_distance(const Vec3& p, const Vec3& x, const Vec3& y, const Vec3& z) {
  const std::array<Vec3, 3> v = sorted_corners(x, y, z);
  const Vec3 &a = v[0], &b = v[1], &c = v[2];
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  if (nn > 0 && std::isfinite(nn)) {
    const Vec3 pa = a - p, pb = b - p, pc = c - p;
    if (dot(cross(pa, pb), n) >= 0 && dot(cross(pb, pc), n) >= 0 && dot(cross(pc, pa), n) >= 0) {
      const double h = dot(pa, n);
      return h * h / nn;
    }
  }
  return std::min({segment_squared_distance(p, a, b), segment_squared_distance(p, b, c), segment_squared_distance(p, c, a)});
}

long long distance_exact_evaluations() { return exact_evaluations; }

}  // namespace hexref::exact
