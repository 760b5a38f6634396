#include "exact/hex_validity.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hex_mesh.h"
#include "exact/filtered_number.h"
#include "exact/predicates.h"

namespace hexref::exact {
namespace {

using Corners = std::array<Vec3, 8>;

// VTK index of the corner at parameter (i, j, k) in {0, 1}^3.
constexpr int kVtk[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};

constexpr int idx(int a, int b, int c) { return a + 3 * b + 9 * c; }

// ---- Number types: double (the static filter), FilteredNumber, mpq_class (exact) ----

inline double half(double x) { return 0.5 * x; }
inline FilteredNumber half(FilteredNumber x) { return {0.5 * x.v, 0.5 * x.e + filtered_detail::kUnderflow}; }
inline mpq_class half(const mpq_class& x) {
  mpq_class r;
  mpq_div_2exp(r.get_mpq_t(), x.get_mpq_t(), 1);
  return r;
}

// A sign that may be uncertain (the filter); exact numbers are always certain.
inline bool sign_of(const FilteredNumber& x, Sign& s) { return certified_sign(x, s); }
inline bool sign_of(const mpq_class& x, Sign& s) {
  s = sign_of_int(sgn(x));
  return true;
}
inline double lower_of(const FilteredNumber& x) { return x.v - x.e; }
inline double upper_of(const FilteredNumber& x) { return x.v + x.e; }
inline double lower_of(const mpq_class& x) { return x.get_d(); }
inline double upper_of(const mpq_class& x) { return x.get_d(); }

template <class N>
struct V3 {
  N x, y, z;
};
template <class N>
V3<N> operator+(const V3<N>& a, const V3<N>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class N>
V3<N> operator-(const V3<N>& a, const V3<N>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class N>
V3<N> half(const V3<N>& a) { return {half(a.x), half(a.y), half(a.z)}; }
template <class N>
N triple(const V3<N>& a, const V3<N>& b, const V3<N>& c) {
  return a.x * (b.y * c.z - b.z * c.y) + a.y * (b.z * c.x - b.x * c.z) + a.z * (b.x * c.y - b.y * c.x);
}

template <class N>
V3<N> lift(const Vec3& p);
template <>
V3<double> lift(const Vec3& p) { return {p.x, p.y, p.z}; }
template <>
V3<mpq_class> lift(const Vec3& p) { return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)}; }

// a at t = 0, b at t = 1, their mean at t = 1/2 (t given in halves: 0, 1, 2).
template <class T>
T at_half_steps(const T& a, const T& b, int t) { return t == 0 ? a : t == 2 ? b : half(a + b); }

// det J on the grid {0, 1/2, 1}^3, index idx(a, b, c) for (a/2, b/2, c/2). x_u depends on (v, w) only (it is
// bilinear in them), x_v on (u, w), x_w on (u, v): 9 vectors each, from the 4 edge vectors of each direction.
template <class N>
std::array<N, 27> grid_values(const std::array<V3<N>, 8>& x) {
  V3<N> p[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) p[i][j][k] = x[kVtk[i][j][k]];
  V3<N> du[2][2], dv[2][2], dw[2][2];
  for (int s = 0; s < 2; ++s)
    for (int t = 0; t < 2; ++t) {
      du[s][t] = p[1][s][t] - p[0][s][t];
      dv[s][t] = p[s][1][t] - p[s][0][t];
      dw[s][t] = p[s][t][1] - p[s][t][0];
    }
  V3<N> xu[3][3], xv[3][3], xw[3][3];  // xu[b][c], xv[a][c], xw[a][b]
  for (int s = 0; s < 3; ++s)
    for (int t = 0; t < 3; ++t) {
      xu[s][t] = at_half_steps(at_half_steps(du[0][0], du[1][0], s), at_half_steps(du[0][1], du[1][1], s), t);
      xv[s][t] = at_half_steps(at_half_steps(dv[0][0], dv[1][0], s), at_half_steps(dv[0][1], dv[1][1], s), t);
      xw[s][t] = at_half_steps(at_half_steps(dw[0][0], dw[1][0], s), at_half_steps(dw[0][1], dw[1][1], s), t);
    }
  std::array<N, 27> f;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) f[idx(a, b, c)] = triple(xu[b][c], xv[a][c], xw[a][b]);
  return f;
}

template <class N>
std::array<N, 27> grid_values(const Corners& x) {
  std::array<V3<N>, 8> lifted;
  for (int c = 0; c < 8; ++c) lifted[c] = lift<N>(x[c]);
  return grid_values(lifted);
}

// Grid values to Bernstein coefficients of degree (2,2,2), in place: (f0, f_half, f1) -> (f0, 2 f_half -
// (f0 + f1) / 2, f1) along each axis.
template <class N>
void to_bernstein(std::array<N, 27>& f) {
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 3; ++s)
      for (int t = 0; t < 3; ++t) {
        const int i0 = axis == 0 ? idx(0, s, t) : axis == 1 ? idx(s, 0, t) : idx(s, t, 0);
        const int step = axis == 0 ? 1 : axis == 1 ? 3 : 9;
        N& mid = f[i0 + step];
        mid = (mid + mid) - half(f[i0] + f[i0 + 2 * step]);
      }
}

// ---- Static filter: plain doubles and one a-priori error bound ----
//
// With U, V, W the largest coordinate magnitudes of the computed u-, v- and w-edge vectors (each computed edge
// within a relative 2^-53 of the exact one), every grid value of det J is within 86 eps U V W of the exact one
// (eps = 2^-53: 3 roundings in each interpolated derivative, 5 in each of the 6 products of the triple product,
// |det| <= 6 U V W), the Bernstein conversion multiplies that by at most 3 per axis and adds its own roundings
// (at most 243 eps times 6 U V W): 3780 eps U V W in all, less than 2^12 eps U V W. The filter uses twice that,
// 2^-40 U V W, so that the bound's own rounding and the (1 + eps) between computed and exact U, V, W are covered.
// Valid only without underflow or overflow: U, V, W in [2^-280, 2^280], else the filter abstains.
struct StaticCoefficients {
  std::array<double, 27> b;
  double bound = INFINITY;  // certified |b[i] - exact b[i]| for every i; infinite when the filter abstains
};

StaticCoefficients static_coefficients(const Corners& x) {
  StaticCoefficients s;
  s.b = grid_values<double>(x);
  to_bernstein(s.b);
  double u = 0, v = 0, w = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int c = 0; c < 3; ++c) {
        u = std::max(u, std::fabs(x[kVtk[1][i][j]][c] - x[kVtk[0][i][j]][c]));
        v = std::max(v, std::fabs(x[kVtk[i][1][j]][c] - x[kVtk[i][0][j]][c]));
        w = std::max(w, std::fabs(x[kVtk[i][j][1]][c] - x[kVtk[i][j][0]][c]));
      }
  const auto in_range = [](double t) { return t >= 0x1p-280 && t <= 0x1p+280; };  // false for NaN
  if (in_range(u) && in_range(v) && in_range(w)) s.bound = 0x1p-40 * u * v * w;
  return s;
}

bool all_above(const std::array<double, 27>& b, double bound) {
  for (double c : b)
    if (!(c > bound)) return false;
  return true;
}

// ---- Subdivision (de Casteljau at 1/2 along each axis), on any number type ----

template <class N>
struct Cube {
  std::array<N, 27> b;
  int depth = 0;
  std::array<int64_t, 3> origin{};  // in units of 2^-kMaxDepth
};

// (b0, b1, b2) along one axis -> the 5 values whose windows [0..2] and [2..4] are the two halves.
template <class N>
void split_line(const N& b0, const N& b1, const N& b2, N out[5]) {
  out[0] = b0;
  out[1] = half(b0 + b1);
  out[3] = half(b1 + b2);
  out[2] = half(out[1] + out[3]);
  out[4] = b2;
}

// The 8 children of a cube, in the order (s, t, r) = (0,0,0), (1,0,0), ... (r slowest).
template <class N>
std::array<Cube<N>, 8> split(const Cube<N>& cube) {
  // 5x5x5 lattice of half-cube coefficients, built one axis at a time.
  std::array<N, 125> g;
  auto at = [&](int a, int b, int c) -> N& { return g[a + 5 * b + 25 * c]; };
  N line[5];
  for (int b = 0; b < 3; ++b)
    for (int c = 0; c < 3; ++c) {
      split_line(cube.b[idx(0, b, c)], cube.b[idx(1, b, c)], cube.b[idx(2, b, c)], line);
      for (int a = 0; a < 5; ++a) at(a, 2 * b, 2 * c) = line[a];
    }
  for (int a = 0; a < 5; ++a)
    for (int c = 0; c < 3; ++c) {
      split_line(at(a, 0, 2 * c), at(a, 2, 2 * c), at(a, 4, 2 * c), line);
      for (int b = 0; b < 5; ++b) at(a, b, 2 * c) = line[b];
    }
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      split_line(at(a, b, 0), at(a, b, 2), at(a, b, 4), line);
      for (int c = 0; c < 5; ++c) at(a, b, c) = line[c];
    }
  std::array<Cube<N>, 8> children;
  const int64_t size = int64_t(1) << (kMaxDepth - cube.depth - 1);
  for (int r = 0; r < 2; ++r)
    for (int t = 0; t < 2; ++t)
      for (int s = 0; s < 2; ++s) {
        Cube<N>& child = children[s + 2 * t + 4 * r];
        child.depth = cube.depth + 1;
        child.origin = {cube.origin[0] + s * size, cube.origin[1] + t * size, cube.origin[2] + r * size};
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c) child.b[idx(a, b, c)] = at(2 * s + a, 2 * t + b, 2 * r + c);
      }
  return children;
}

mpq_class exact_det_at(const Corners& x, const std::array<mpq_class, 3>& t);

struct Search {
  enum class End { Valid, Witness, Uncertain, Limit } end = End::Valid;
  std::array<int64_t, 3> witness{};
  double lower = INFINITY, upper = -INFINITY;  // bounds of det J over the leaves that proved validity
  int cubes = 0;
};

// Depth-first over sub-cubes, children in a fixed order: the same witness for every run. At most `max_cubes`.
// `resolve(coefficient, point, sign)` decides a corner coefficient whose sign the number type cannot: it writes
// the exact sign of det J at that point and, when positive, replaces the coefficient by a certain one; false
// gives up.
template <class N, class Resolve>
Search search(const std::array<N, 27>& top, int max_cubes, Resolve&& resolve) {
  Search out;
  std::vector<Cube<N>> stack(1);
  stack[0].b = top;
  while (!stack.empty()) {
    Cube<N> cube = std::move(stack.back());
    stack.pop_back();
    if (++out.cubes > max_cubes) return out.end = Search::End::Limit, out;
    const int64_t size = int64_t(1) << (kMaxDepth - cube.depth);
    for (int c = 0; c < 8; ++c) {
      const int a = (c & 1) * 2, b = (c >> 1 & 1) * 2, d = (c >> 2) * 2;
      const std::array<int64_t, 3> point = {cube.origin[0] + (a / 2) * size, cube.origin[1] + (b / 2) * size,
                                            cube.origin[2] + (d / 2) * size};
      N& corner = cube.b[idx(a, b, d)];
      Sign s;
      if (!sign_of(corner, s) && !resolve(corner, point, s)) return out.end = Search::End::Uncertain, out;
      if (s != Sign::Positive) {
        out.end = Search::End::Witness;
        out.witness = point;
        return out;
      }
    }
    bool positive = true;
    for (const N& coefficient : cube.b) {
      Sign s;
      if (!sign_of(coefficient, s) || s != Sign::Positive) { positive = false; break; }
    }
    if (positive) {
      for (const N& coefficient : cube.b) {
        out.lower = std::min(out.lower, lower_of(coefficient));
        out.upper = std::max(out.upper, upper_of(coefficient));
      }
      continue;
    }
    if (cube.depth == kMaxDepth) return out.end = Search::End::Limit, out;
    auto children = split(cube);
    for (int i = 7; i >= 0; --i) stack.push_back(std::move(children[i]));
  }
  return out;
}

// det J at a parameter point, exactly.
mpq_class exact_det_at(const Corners& x, const std::array<mpq_class, 3>& t) {
  V3<mpq_class> p[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) p[i][j][k] = lift<mpq_class>(x[kVtk[i][j][k]]);
  const auto mix = [](const V3<mpq_class>& a, const V3<mpq_class>& b, const mpq_class& s) {
    return V3<mpq_class>{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
  };
  const mpq_class &u = t[0], &v = t[1], &w = t[2];
  // x_u = bilinear in (v, w) of p[1][.][.] - p[0][.][.], and likewise.
  const V3<mpq_class> xu = mix(mix(p[1][0][0] - p[0][0][0], p[1][1][0] - p[0][1][0], v),
                               mix(p[1][0][1] - p[0][0][1], p[1][1][1] - p[0][1][1], v), w);
  const V3<mpq_class> xv = mix(mix(p[0][1][0] - p[0][0][0], p[1][1][0] - p[1][0][0], u),
                               mix(p[0][1][1] - p[0][0][1], p[1][1][1] - p[1][0][1], u), w);
  const V3<mpq_class> xw = mix(mix(p[0][0][1] - p[0][0][0], p[1][0][1] - p[1][0][0], u),
                               mix(p[0][1][1] - p[0][1][0], p[1][1][1] - p[1][1][0], u), v);
  return triple(xu, xv, xw);
}

bool corners_finite(const Corners& x) {
  return std::all_of(x.begin(), x.end(), [](const Vec3& p) { return is_finite(p); });
}

double distortion_of(double lower, double upper) {
  if (!(upper > 0)) return 0;
  return lower / upper * (1 - 0x1p-50);  // rounded down: a lower bound
}

// Not valid: min det J <= 0, so the ratio is <= 0; bounded below by the top-level coefficients (-1 when none is
// positive). Degenerate hexes have a touching zero: 0.
double invalid_distortion(const StaticCoefficients& s) {
  const auto [lo, hi] = std::minmax_element(s.b.begin(), s.b.end());
  if (!std::isfinite(s.bound) || !(*hi + s.bound > 0)) return -1;
  return std::min(0.0, (*lo - s.bound) / (*hi + s.bound));
}

void set_witness(HexCertificate& cert, const Corners& x, const std::array<int64_t, 3>& at) {
  const double scale = std::ldexp(1.0, -kMaxDepth);
  std::array<mpq_class, 3> t;
  int corner_bits[3];
  bool on_corner = true;
  for (int i = 0; i < 3; ++i) {
    cert.witness[i] = static_cast<double>(at[i]) * scale;  // dyadic, exact
    t[i] = mpq_class(cert.witness[i]);
    on_corner = on_corner && (at[i] == 0 || at[i] == (int64_t(1) << kMaxDepth));
    corner_bits[i] = at[i] == 0 ? 0 : 1;
  }
  cert.witness_det = exact_det_at(x, t).get_d();
  cert.corner = on_corner ? kVtk[corner_bits[0]][corner_bits[1]][corner_bits[2]] : -1;
  cert.validity = on_corner ? HexValidity::InvalidCorner : HexValidity::InvalidInterior;
}

// Applies a search that ended in a verdict (the rational one always does; the filtered one when Valid or Witness).
void apply(const Search& s, const Corners& x, HexCertificate& cert) {
  cert.cubes += s.cubes;
  if (s.end == Search::End::Valid) {
    cert.validity = HexValidity::Valid;
    cert.distortion = distortion_of(s.lower, s.upper);
  } else if (s.end == Search::End::Witness) {
    set_witness(cert, x, s.witness);
  } else {
    cert.validity = HexValidity::Degenerate;
  }
}

}  // namespace

// ---- The centre bound: a cheaper sufficient condition, tried before the coefficients ----
//
// x_u(v, w) is the bilinear interpolation of the four u-edge vectors E_k, so x_u = C_u + D_u with C_u their mean
// and D_u(v, w) the bilinear interpolation of the deviations E_k - C_u; likewise x_v, x_w. Expanding
// det[C_u + D_u, C_v + D_v, C_w + D_w] multilinearly: det C; three terms linear in one D, e.g. D_u . (C_v x C_w),
// bilinear in (v, w), so bounded in magnitude by its largest value at the four corners (E_k - C_u) . (C_v x C_w);
// four terms with two or three D's, bounded by Hadamard's inequality with r_a = max_k |E_k - C_a| (a convex
// combination's norm is at most the largest) and |C_a|. det C above the sum of those bounds proves det J > 0 on
// the whole cube. It holds for every parallelepiped not flat below the margin (no deviation) and for the mildly twisted hexes that fill
// most meshes, with a third of the coefficients' arithmetic.
//
// Rounding (eps = 2^-53; U, V, W the largest edge coordinates per axis, as in the static filter): a computed mean
// is within 3 eps U per coordinate of the exact one (5.3 eps U in norm), a computed deviation within 10.6 eps U,
// a computed norm within 2.6 eps relative; so |C_a| (1 + 2^-50) + 2^-48 U and r_a (1 + 2^-50) + 2^-48 U bound the
// exact values from above, and the Hadamard terms increase with them. det C and each linear term, computed from
// the computed means and deviations, are within 2^8 eps U V W = 2^-45 U V W of the exact values (their own
// roundings, < 2^6 eps U V W, and the inputs' errors through Hadamard, < 2^7 eps U V W). The sum of the positive
// bounds is rounded up by the factor 1 + 2^-48, and the test asks for a margin of 2^-40 U V W (the static
// filter's), four times more than the 2^-43 U V W that these errors add up to. U, V, W in [2^-280, 2^280].
bool centre_bound_proves_valid(const std::array<Vec3, 8>& x) {
  V3<double> e[3][4];  // e[axis][k]: the four edge vectors along each parameter axis
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      e[0][2 * i + j] = lift<double>(x[kVtk[1][i][j]]) - lift<double>(x[kVtk[0][i][j]]);
      e[1][2 * i + j] = lift<double>(x[kVtk[i][1][j]]) - lift<double>(x[kVtk[i][0][j]]);
      e[2][2 * i + j] = lift<double>(x[kVtk[i][j][1]]) - lift<double>(x[kVtk[i][j][0]]);
    }
  double scale[3];
  for (int a = 0; a < 3; ++a) {
    scale[a] = 0;
    for (const V3<double>& d : e[a]) scale[a] = std::max({scale[a], std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    if (!(scale[a] >= 0x1p-280 && scale[a] <= 0x1p+280)) return false;  // also NaN
  }
  const auto dot = [](const V3<double>& a, const V3<double>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  const auto cross = [](const V3<double>& a, const V3<double>& b) {
    return V3<double>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  V3<double> c[3], d[3][4];
  for (int a = 0; a < 3; ++a) {
    const V3<double> sum = (e[a][0] + e[a][1]) + (e[a][2] + e[a][3]);
    c[a] = {0.25 * sum.x, 0.25 * sum.y, 0.25 * sum.z};
    for (int k = 0; k < 4; ++k) d[a][k] = e[a][k] - c[a];
  }
  const V3<double> normal[3] = {cross(c[1], c[2]), cross(c[2], c[0]), cross(c[0], c[1])};
  double linear = 0, n[3], r[3];
  for (int a = 0; a < 3; ++a) {
    double spread2 = 0, along = 0;
    for (int k = 0; k < 4; ++k) {
      spread2 = std::max(spread2, dot(d[a][k], d[a][k]));
      along = std::max(along, std::fabs(dot(d[a][k], normal[a])));
    }
    linear += along;
    n[a] = std::sqrt(dot(c[a], c[a])) * (1 + 0x1p-50) + 0x1p-48 * scale[a];
    r[a] = std::sqrt(spread2) * (1 + 0x1p-50) + 0x1p-48 * scale[a];
  }
  const double higher = r[0] * r[1] * n[2] + r[0] * n[1] * r[2] + n[0] * r[1] * r[2] + r[0] * r[1] * r[2];
  return dot(c[0], normal[0]) > (linear + higher) * (1 + 0x1p-48) + 0x1p-40 * scale[0] * scale[1] * scale[2];
}

const char* validity_name(HexValidity v) {
  switch (v) {
    case HexValidity::Valid: return "valid";
    case HexValidity::InvalidCorner: return "invalid-corner";
    case HexValidity::InvalidInterior: return "invalid-interior";
    case HexValidity::Degenerate: return "degenerate";
  }
  return "?";
}

std::array<double, 27> jacobian_bernstein_coefficients(const std::array<Vec3, 8>& x) {
  return static_coefficients(x).b;
}

bool hex_certified_valid(const std::array<Vec3, 8>& x) {
  if (centre_bound_proves_valid(x)) return true;
  const StaticCoefficients s = static_coefficients(x);
  if (all_above(s.b, s.bound)) return true;
  return certify_hex(x).validity == HexValidity::Valid;
}

HexCertificate certify_hex(const std::array<Vec3, 8>& x) {
  HexCertificate cert;
  if (!corners_finite(x)) {
    cert.validity = HexValidity::Degenerate;
    return cert;
  }
  const StaticCoefficients s = static_coefficients(x);
  if (all_above(s.b, s.bound)) {
    cert.cubes = 1;
    const auto [lo, hi] = std::minmax_element(s.b.begin(), s.b.end());
    cert.distortion = distortion_of(*lo - s.bound, *hi + s.bound);
    return cert;
  }
  // The corner test first: exact, and the cheap way to the most common failure.
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    if (orient3d(x[c], x[n[0]], x[n[1]], x[n[2]]) != Sign::Positive) {
      const int64_t one = int64_t(1) << kMaxDepth;  // the corner's parameters, in the witness's units
      set_witness(cert, x, {(c == 1 || c == 2 || c == 5 || c == 6) * one, (c == 2 || c == 3 || c == 6 || c == 7) * one,
                            (c >= 4) * one});
      cert.distortion = invalid_distortion(s);
      cert.cubes = 1;
      return cert;
    }
  }
  if (std::isfinite(s.bound)) {
    std::array<FilteredNumber, 27> top;
    for (int i = 0; i < 27; ++i) top[i] = {s.b[i], s.bound};
    // A corner coefficient too close to 0 for the filter is det J at that corner: evaluated exactly, it is 0 or
    // negative (a witness) or replaced by its rounding, within one ulp.
    const double scale = std::ldexp(1.0, -kMaxDepth);
    auto resolve = [&](FilteredNumber& corner, const std::array<int64_t, 3>& point, Sign& sign) {
      const mpq_class det = exact_det_at(x, {mpq_class(point[0] * scale), mpq_class(point[1] * scale),
                                             mpq_class(point[2] * scale)});
      sign = sign_of_int(sgn(det));
      if (sign != Sign::Positive) return true;
      const double rounded = det.get_d();  // truncated: within one ulp
      if (!(rounded >= 0x1p-1000)) return false;  // no certain double for it: the rational path decides
      corner = {rounded, rounded * 0x1p-52};
      return true;
    };
    // Decided, or undecided at the budget: the rational path signs the interior coefficients the filter cannot
    // and so proves sub-cubes sooner.
    const Search filtered = search(top, kMaxCubes, resolve);
    if (filtered.end == Search::End::Valid || filtered.end == Search::End::Witness) {
      apply(filtered, x, cert);
      if (cert.validity != HexValidity::Valid) cert.distortion = invalid_distortion(s);
      return cert;
    }
    cert.cubes += filtered.cubes;
  }
  cert.exact_fallback = true;
  std::array<mpq_class, 27> top = grid_values<mpq_class>(x);
  to_bernstein(top);
  apply(search(top, kMaxExactCubes, [](mpq_class&, const std::array<int64_t, 3>&, Sign&) { return false; }), x, cert);
  if (cert.validity != HexValidity::Valid) cert.distortion = invalid_distortion(s);
  return cert;
}

}  // namespace hexref::exact
