#include "exact/predicates.h"

#include <gmpxx.h>

#include <cmath>

#include "exact/error_free.h"

namespace hexref::exact {
namespace {

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;

thread_local PredicateCounters counters;

// The static bounds assume no underflow or overflow: outside this range (or for NaN) go exact.
bool in_filter_range(double bound) { return bound > 0x1p-900 && bound < 0x1p+900; }

// When the permanent is exactly zero and no difference is so small that a product of three (orient3d's terms)
// could underflow, every term has an exactly-zero factor (a rounded difference is zero iff the exact one is),
// so the exact determinant is zero. (2^-340 cubed is above the smallest normal double, 2^-1022.)
bool tiny(double d) { return d != 0 && std::fabs(d) < 0x1p-340; }

Sign sign_of(const mpq_class& q) { return sign_of_int(sgn(q)); }

Sign orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy) {
  ++counters.orient2d_exact;
  mpq_class abx = mpq_class(bx) - mpq_class(ax), aby = mpq_class(by) - mpq_class(ay);
  mpq_class acx = mpq_class(cx) - mpq_class(ax), acy = mpq_class(cy) - mpq_class(ay);
  return sign_of(abx * acy - aby * acx);
}

Sign orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  ++counters.orient3d_exact;
  mpq_class m[3][3];
  const Vec3* p[3] = {&b, &c, &d};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m[r][k] = mpq_class((*p[r])[k]) - mpq_class(a[k]);
  mpq_class det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                  m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                  m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return sign_of(det);
}

}  // namespace

Sign orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  const double bound = kOrient2dBound * (std::fabs(left) + std::fabs(right));
  if (in_filter_range(bound)) {
    if (det > bound) return Sign::Positive;
    if (-det > bound) return Sign::Negative;
  }
  if (bound == 0 && !tiny(bx - ax) && !tiny(by - ay) && !tiny(cx - ax) && !tiny(cy - ay)) return Sign::Zero;
  // Two equal points make the determinant exactly zero (a zero or repeated column): frequent where octree box
  // corners coincide with lattice vertices.
  if ((bx == cx && by == cy) || (ax == bx && ay == by) || (ax == cx && ay == cy)) return Sign::Zero;
  Sign exact_sign;
  if (exact_det2_of_differences(bx, ax, cy, ay, by, ay, cx, ax, exact_sign)) return exact_sign;
  return orient2d_exact(ax, ay, bx, by, cx, cy);
}

Sign orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j) {
  return orient2d(a[i], a[j], b[i], b[j], c[i], c[j]);
}

Sign orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double bx = b.x - a.x, by = b.y - a.y, bz = b.z - a.z;
  const double cx = c.x - a.x, cy = c.y - a.y, cz = c.z - a.z;
  const double dx = d.x - a.x, dy = d.y - a.y, dz = d.z - a.z;
  const double m1 = cy * dz, m2 = cz * dy;
  const double m3 = cz * dx, m4 = cx * dz;
  const double m5 = cx * dy, m6 = cy * dx;
  const double det = bx * (m1 - m2) + by * (m3 - m4) + bz * (m5 - m6);
  const double permanent = (std::fabs(m1) + std::fabs(m2)) * std::fabs(bx) +
                           (std::fabs(m3) + std::fabs(m4)) * std::fabs(by) +
                           (std::fabs(m5) + std::fabs(m6)) * std::fabs(bz);
  const double bound = kOrient3dBound * permanent;
  if (in_filter_range(bound)) {
    if (det > bound) return Sign::Positive;
    if (-det > bound) return Sign::Negative;
  }
  if (permanent == 0 && !tiny(bx) && !tiny(by) && !tiny(bz) && !tiny(cx) && !tiny(cy) && !tiny(cz) &&
      !tiny(dx) && !tiny(dy) && !tiny(dz))
    return Sign::Zero;
  return orient3d_exact(a, b, c, d);
}

PredicateCounters predicate_counters() { return counters; }

}  // namespace hexref::exact
