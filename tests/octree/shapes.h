// Small closed test surfaces and brute-force references for the octree tests.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include <gmpxx.h>

#include "core/surface.h"
#include "exact/point_triangle_distance.h"
#include "exact/triangle_box.h"

namespace hexref::testing {

// Octahedron |x|+|y|+|z| = m subdivided on its integer lattice, projected to the sphere of radius r about c:
// 8 m^2 triangles, outward oriented.
inline SurfaceMesh octa_sphere(int m, double r = 1.0, Vec3 c = {0, 0, 0}) {
  SurfaceMesh mesh;
  std::map<std::array<int, 3>, uint32_t> index;
  auto vertex = [&](std::array<int, 3> q) {
    auto [it, added] = index.try_emplace(q, static_cast<uint32_t>(mesh.vertices.size()));
    if (added) {
      Vec3 v{double(q[0]), double(q[1]), double(q[2])};
      mesh.vertices.push_back(c + (r / norm(v)) * v);
    }
    return it->second;
  };
  for (int octant = 0; octant < 8; ++octant) {
    const int sx = octant & 1 ? -1 : 1, sy = octant & 2 ? -1 : 1, sz = octant & 4 ? -1 : 1;
    auto at = [&](int i, int j) { return vertex({sx * i, sy * j, sz * (m - i - j)}); };
    auto add = [&](uint32_t a, uint32_t b, uint32_t d) {
      const Vec3 n = cross(mesh.vertices[b] - mesh.vertices[a], mesh.vertices[d] - mesh.vertices[a]);
      if (dot(n, mesh.vertices[a] - c) < 0) std::swap(b, d);
      mesh.triangles.push_back({a, b, d});
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        add(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 2 <= m) add(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  return mesh;
}

// Torus with major radius R and minor radius r about the z axis, from an nu x nv grid, outward oriented.
inline SurfaceMesh torus(int nu, int nv, double R = 1.0, double r = 0.35) {
  SurfaceMesh mesh;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      mesh.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      // (u, v) increasing is outward-consistent with this order.
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

// Axis-aligned box [0, n]^3 with every face split into an n x n grid of unit squares, two triangles each
// (diagonals alternate so that both diagonal directions occur). Integer coordinates: all exact.
inline SurfaceMesh grid_box(int n) {
  SurfaceMesh mesh;
  std::map<std::array<int, 3>, uint32_t> index;
  auto vertex = [&](std::array<int, 3> q) {
    auto [it, added] = index.try_emplace(q, static_cast<uint32_t>(mesh.vertices.size()));
    if (added) mesh.vertices.push_back({double(q[0]), double(q[1]), double(q[2])});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          auto at = [&](int a, int b) {
            std::array<int, 3> q{};
            q[axis] = side * n;
            q[u] = a;
            q[w] = b;
            return vertex(q);
          };
          uint32_t q00 = at(i, j), q10 = at(i + 1, j), q11 = at(i + 1, j + 1), q01 = at(i, j + 1);
          // Counter-clockwise in (u, w) has normal +axis; flip on the low side.
          std::array<Tri, 2> t = ((i + j) % 2 == 0) ? std::array<Tri, 2>{Tri{q00, q10, q11}, Tri{q00, q11, q01}}
                                                    : std::array<Tri, 2>{Tri{q00, q10, q01}, Tri{q10, q11, q01}};
          for (Tri tri : t) {
            if (side == 0) std::swap(tri[1], tri[2]);
            mesh.triangles.push_back(tri);
          }
        }
  return mesh;
}

// Reference squared distance in rationals via the Gram system (different formulas from the library).
inline mpq_class reference_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  using Q3 = std::array<mpq_class, 3>;
  auto q = [](const Vec3& v) { return Q3{mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)}; };
  const Q3 P = q(p), A = q(a), B = q(b), C = q(c);
  auto d2 = [](const Q3& x, const Q3& y) {
    mpq_class s = 0;
    for (int k = 0; k < 3; ++k) s += (x[k] - y[k]) * (x[k] - y[k]);
    return s;
  };
  auto seg = [&](const Q3& x, const Q3& y) {
    mpq_class num = 0, den = 0;
    for (int k = 0; k < 3; ++k) {
      num += (P[k] - x[k]) * (y[k] - x[k]);
      den += (y[k] - x[k]) * (y[k] - x[k]);
    }
    if (sgn(den) == 0) return d2(P, x);
    mpq_class t = num / den;
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    Q3 z;
    for (int k = 0; k < 3; ++k) z[k] = x[k] + t * (y[k] - x[k]);
    return d2(P, z);
  };
  mpq_class best = seg(A, B);
  for (const mpq_class& s : {seg(B, C), seg(C, A)})
    if (s < best) best = s;
  mpq_class g11 = 0, g12 = 0, g22 = 0, r1 = 0, r2 = 0;
  for (int k = 0; k < 3; ++k) {
    const mpq_class e1 = B[k] - A[k], e2 = C[k] - A[k], ep = P[k] - A[k];
    g11 += e1 * e1; g12 += e1 * e2; g22 += e2 * e2; r1 += e1 * ep; r2 += e2 * ep;
  }
  const mpq_class det = g11 * g22 - g12 * g12;
  if (sgn(det) != 0) {
    const mpq_class s = (r1 * g22 - r2 * g12) / det, t = (g11 * r2 - g12 * r1) / det;
    if (s >= 0 && t >= 0 && s + t <= 1) {
      Q3 z;
      for (int k = 0; k < 3; ++k) z[k] = A[k] + s * (B[k] - A[k]) + t * (C[k] - A[k]);
      const mpq_class f = d2(P, z);
      if (f < best) best = f;
    }
  }
  return best;
}

inline std::vector<uint32_t> brute_meeting_box(const SurfaceMesh& m, const Box3& box) {
  std::vector<uint32_t> out;
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    const Tri& tri = m.triangles[t];
    if (exact::triangle_meets_box(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]], box)) out.push_back(t);
  }
  return out;
}

inline Sign brute_compare_distance(const SurfaceMesh& m, const Vec3& p, double w) {
  Sign best = Sign::Positive;
  for (const Tri& tri : m.triangles) {
    const Sign s = exact::compare_squared_distance(p, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]], w);
    if (s == Sign::Negative) return s;
    if (s == Sign::Zero) best = s;
  }
  return best;
}

inline double brute_nearest(const SurfaceMesh& m, const Vec3& p) {
  double best = INFINITY;
  for (const Tri& tri : m.triangles)
    best = std::min(best, exact::squared_distance(p, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
  return best;
}

inline Box3 bounding_box(const SurfaceMesh& m, double pad) {
  Box3 b{m.vertices[0], m.vertices[0]};
  for (const Vec3& v : m.vertices)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], v[k]);
      b.hi[k] = std::max(b.hi[k], v[k]);
    }
  for (int k = 0; k < 3; ++k) {
    b.lo[k] -= pad;
    b.hi[k] += pad;
  }
  return b;
}

}  // namespace hexref::testing
