#include "exact/triangle_box.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>

#include "exact/error_free.h"
#include "exact/predicates.h"

namespace hexref::exact {
namespace {

constexpr double kEpsilon = 0x1p-53;
constexpr double kDet2Bound = (3.0 + 16.0 * kEpsilon) * kEpsilon;  // Shewchuk's orient2d "A" bound

// Sign of det[(qu,qw)-(pu,pw), (su,sw)-(ru,rw)]: the same rounding pattern as orient2d (four differences, two
// products, one subtraction), so the same static bound certifies it.
Sign det2_of_differences(double pu, double pw, double qu, double qw, double ru, double rw, double su, double sw) {
  const double left = (qu - pu) * (sw - rw);
  const double right = (qw - pw) * (su - ru);
  const double det = left - right;
  const double bound = kDet2Bound * (std::fabs(left) + std::fabs(right));
  if (bound > 0x1p-900 && bound < 0x1p+900) {
    if (det > bound) return Sign::Positive;
    if (-det > bound) return Sign::Negative;
  }
  // A zero column (P == Q or R == S) makes the determinant exactly zero.
  if ((pu == qu && pw == qw) || (ru == su && rw == sw)) return Sign::Zero;
  Sign exact_sign;  // error-free when every difference and product is exact (lattice-aligned data)
  if (exact_det2_of_differences(qu, pu, sw, rw, qw, pw, su, ru, exact_sign)) return exact_sign;
  const mpq_class l = (mpq_class(qu) - mpq_class(pu)) * (mpq_class(sw) - mpq_class(rw));
  const mpq_class r = (mpq_class(qw) - mpq_class(pw)) * (mpq_class(su) - mpq_class(ru));
  return sign_of_int(cmp(l, r));
}

bool separated_by_box_normals(const Vec3 v[3], const Box3& box) {
  for (int k = 0; k < 3; ++k) {
    if (box.lo[k] > box.hi[k]) return true;  // empty box
    if (std::min({v[0][k], v[1][k], v[2][k]}) > box.hi[k]) return true;
    if (std::max({v[0][k], v[1][k], v[2][k]}) < box.lo[k]) return true;
  }
  return false;
}

// Axis n = (b-a)x(c-a): n.(q-a) = orient3d(a,b,c,q), and the triangle projects to 0. Only the corners
// extreme along n need testing; they are chosen from the exact signs of n's components.
bool separated_by_triangle_normal(const Vec3 v[3], const Box3& box) {
  Vec3 qmin, qmax;
  for (int k = 0; k < 3; ++k) {
    const Sign nk = orient2d_projected(v[0], v[1], v[2], (k + 1) % 3, (k + 2) % 3);
    qmin[k] = nk == Sign::Positive ? box.lo[k] : box.hi[k];
    qmax[k] = nk == Sign::Positive ? box.hi[k] : box.lo[k];
  }
  return orient3d(v[0], v[1], v[2], qmin) == Sign::Positive || orient3d(v[0], v[1], v[2], qmax) == Sign::Negative;
}

// Axis e_i x (Q-P). With (u,w) the other two coordinates, the projection of q relative to P is
// L(q) = f_u (q_w - P_w) - f_w (q_u - P_u), f = Q - P, i.e. orient2d(P,Q,q) in the (u,w) plane.
// The triangle projects to [min(0,s), max(0,s)] with s = L(R); the box to [L(qmin), L(qmax)].
bool separated_by_edge_axis(const Vec3& P, const Vec3& Q, const Vec3& R, const Box3& box, int u, int w) {
  const bool fu_pos = Q[u] > P[u], fu_neg = Q[u] < P[u];
  const bool fw_pos = Q[w] > P[w], fw_neg = Q[w] < P[w];
  if (!fu_pos && !fu_neg && !fw_pos && !fw_neg) return false;  // zero axis
  // L increases with q_w when f_u > 0 and decreases with q_u when f_w > 0.
  const double max_w = fu_pos ? box.hi[w] : box.lo[w], min_w = fu_pos ? box.lo[w] : box.hi[w];
  const double max_u = fw_pos ? box.lo[u] : box.hi[u], min_u = fw_pos ? box.hi[u] : box.lo[u];
  const Sign s = orient2d(P[u], P[w], Q[u], Q[w], R[u], R[w]);
  // Box entirely above the triangle's interval: L(qmin) > max(0, s).
  const Sign above = s == Sign::Positive
                         ? det2_of_differences(P[u], P[w], Q[u], Q[w], R[u], R[w], min_u, min_w)  // L(qmin) - s
                         : orient2d(P[u], P[w], Q[u], Q[w], min_u, min_w);
  if (above == Sign::Positive) return true;
  // Box entirely below: L(qmax) < min(0, s).
  const Sign below = s == Sign::Negative
                         ? det2_of_differences(P[u], P[w], Q[u], Q[w], R[u], R[w], max_u, max_w)
                         : orient2d(P[u], P[w], Q[u], Q[w], max_u, max_w);
  return below == Sign::Negative;
}

}  // namespace

bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Box3& box) {
  const Vec3 v[3] = {a, b, c};
  if (separated_by_box_normals(v, box)) return false;
  if (separated_by_triangle_normal(v, box)) return false;
  for (int i = 0; i < 3; ++i) {
    const int u = (i + 1) % 3, w = (i + 2) % 3;
    for (int j = 0; j < 3; ++j)
      if (separated_by_edge_axis(v[j], v[(j + 1) % 3], v[(j + 2) % 3], box, u, w)) return false;
  }
  return true;
}

}  // namespace hexref::exact
