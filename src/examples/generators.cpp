// Example surfaces. See generators.h (double constructions only, orientation fixed by construction).
#include "examples/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "core/error.h"

namespace hexref::examples {
namespace {

[[noreturn]] void bad(const std::string& what) { throw Error(ErrorKind::BadOption, what); }

bool finite_vec(Vec3 v) { return is_finite(v); }

// Unit icosahedron (vertices on the unit sphere), faces counter-clockwise seen from outside.
SurfaceMesh unit_icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& v : m.vertices) v = (1.0 / norm(v)) * v;
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9},  {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6},  {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return m;
}

// Splits every triangle in 4 at its edge midpoints, pushed back onto the unit sphere.
SurfaceMesh subdivide_on_sphere(const SurfaceMesh& in) {
  SurfaceMesh out;
  out.vertices = in.vertices;
  std::unordered_map<uint64_t, uint32_t> mid;
  mid.reserve(in.triangles.size() * 2);
  auto midpoint = [&](uint32_t a, uint32_t b) {
    uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, inserted] = mid.try_emplace(key, uint32_t(out.vertices.size()));
    if (inserted) {
      Vec3 p = 0.5 * (out.vertices[a] + out.vertices[b]);
      out.vertices.push_back((1.0 / norm(p)) * p);
    }
    return it->second;
  };
  out.triangles.reserve(in.triangles.size() * 4);
  for (const Tri& t : in.triangles) {
    uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({t[1], bc, ab});
    out.triangles.push_back({t[2], ca, bc});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

SurfaceMesh unit_sphere(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 9) bad("subdivisions must be in 0..9");
  SurfaceMesh m = unit_icosahedron();
  for (int i = 0; i < subdivisions; ++i) m = subdivide_on_sphere(m);
  return m;
}

}  // namespace

SurfaceMesh icosphere(Vec3 centre, double radius, int subdivisions) {
  if (!(radius > 0) || !std::isfinite(radius) || !finite_vec(centre)) bad("icosphere: radius must be > 0 and finite");
  SurfaceMesh m = unit_sphere(subdivisions);
  for (Vec3& v : m.vertices) v = centre + radius * v;
  return m;
}

SurfaceMesh ellipsoid(Vec3 centre, Vec3 radii, int subdivisions) {
  if (!(radii.x > 0 && radii.y > 0 && radii.z > 0) || !finite_vec(radii) || !finite_vec(centre))
    bad("ellipsoid: radii must be > 0 and finite");
  SurfaceMesh m = unit_sphere(subdivisions);
  for (Vec3& v : m.vertices) v = centre + Vec3{radii.x * v.x, radii.y * v.y, radii.z * v.z};
  return m;
}

SurfaceMesh torus(Vec3 centre, double R, double r, int nu, int nv) {
  if (!(r > 0 && r < R) || !std::isfinite(R) || !std::isfinite(r) || !finite_vec(centre)) bad("torus: need 0 < r < R");
  if (nu < 3 || nv < 3 || int64_t(nu) * nv > 50'000'000) bad("torus: need nu, nv >= 3 and nu*nv <= 5e7");
  SurfaceMesh m;
  m.vertices.reserve(size_t(nu) * nv);
  const double two_pi = 2.0 * std::numbers::pi;
  for (int i = 0; i < nu; ++i) {
    double u = two_pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      double v = two_pi * j / nv;
      double ring = R + r * std::cos(v);
      m.vertices.push_back(centre + Vec3{ring * std::cos(u), ring * std::sin(u), r * std::sin(v)});
    }
  }
  auto id = [&](int i, int j) { return uint32_t((i % nu) * nv + (j % nv)); };
  // d/du x d/dv points away from the tube's core circle, so (i,j) (i+1,j) (i+1,j+1) faces outward.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

SurfaceMesh box(Vec3 lo, Vec3 hi, int n) {
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z) || !finite_vec(lo) || !finite_vec(hi))
    bad("box: need lo < hi on every axis");
  if (n < 1 || n > 1024) bad("box: n must be in 1..1024");
  // Grid coordinates per axis, computed once so that shared vertices and face planes agree exactly.
  std::vector<double> grid[3];
  for (int a = 0; a < 3; ++a) {
    for (int i = 0; i <= n; ++i) grid[a].push_back(i == n ? hi[a] : lo[a] + (hi[a] - lo[a]) * (double(i) / n));
  }
  SurfaceMesh m;
  std::unordered_map<uint64_t, uint32_t> ids;
  auto vertex = [&](int p[3]) {
    uint64_t key = (uint64_t(p[0]) << 42) | (uint64_t(p[1]) << 21) | uint64_t(p[2]);
    auto [it, inserted] = ids.try_emplace(key, uint32_t(m.vertices.size()));
    if (inserted) m.vertices.push_back({grid[0][p[0]], grid[1][p[1]], grid[2][p[2]]});
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      // (b, c, a) right-handed gives normal +a; swapping b and c gives -a.
      int b = (a + 1) % 3, c = (a + 2) % 3;
      if (side == 0) std::swap(b, c);
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
          uint32_t q[4];
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            int p[3];
            p[a] = side * n;
            p[b] = u + du[k];
            p[c] = v + dv[k];
            q[k] = vertex(p);
          }
          m.triangles.push_back({q[0], q[1], q[2]});
          m.triangles.push_back({q[0], q[2], q[3]});
        }
    }
  return m;
}

SurfaceMesh merge(const std::vector<SurfaceMesh>& parts) {
  SurfaceMesh m;
  for (const SurfaceMesh& p : parts) {
    const uint32_t base = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const Tri& t : p.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return m;
}

SurfaceMesh flipped(const SurfaceMesh& mesh) {
  SurfaceMesh m = mesh;
  for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

std::vector<std::string> example_names() {
  return {"icosphere", "torus", "two-ellipsoids", "nested-spheres", "sharp-box"};
}

SurfaceMesh example(const std::string& name) {
  // Centres and sizes are slightly off dyadic values so meshing tests avoid accidental degeneracies.
  const Vec3 c{0.013, 0.021, 0.007};
  if (name == "icosphere") return icosphere(c, 1.0, 3);
  if (name == "torus") return torus(c, 1.0, 0.37, 48, 24);
  if (name == "two-ellipsoids")
    return merge({ellipsoid({-0.613, 0.021, 0.007}, {0.503, 0.331, 0.271}, 3),
                  ellipsoid({0.637, 0.013, -0.011}, {0.413, 0.367, 0.293}, 3)});
  if (name == "nested-spheres")  // both outward: repairing the inner one's orientation is not done here
    return merge({icosphere(c, 1.0, 3), icosphere(c + Vec3{0.031, -0.017, 0.023}, 0.457, 2)});
  if (name == "sharp-box") return box({-0.487, -0.493, -0.511}, {0.509, 0.503, 0.497}, 4);
  throw Error(ErrorKind::BadOption, "unknown example '" + name + "'");
}

}  // namespace hexref::examples
