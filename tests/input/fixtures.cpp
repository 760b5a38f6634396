#include "fixtures.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "input/components.h"
#include "input/orient.h"

namespace hexref::fixtures {

SurfaceMesh tetrahedron(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  SurfaceMesh m{{a, b, c, d}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
  const double det = dot(b - a, cross(c - a, d - a));
  if (det < 0) m = reversed(m);
  return m;
}

SurfaceMesh box_surface(Vec3 lo, Vec3 hi, int n) {
  SurfaceMesh m;
  std::map<std::tuple<int, int, int>, uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.try_emplace({i, j, k}, static_cast<uint32_t>(m.vertices.size()));
    if (fresh) {
      const int ijk[3] = {i, j, k};
      Vec3 p;
      for (int a = 0; a < 3; ++a) p[a] = ijk[a] == n ? hi[a] : lo[a] + (hi[a] - lo[a]) * ijk[a] / n;
      m.vertices.push_back(p);
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      // (e_u x e_v) = +e_axis; swap for the low side so that (u, v) runs counter-clockwise seen from outside.
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int s = 0; s < n; ++s)
        for (int t = 0; t < n; ++t) {
          auto corner = [&](int ds, int dt) {
            int ijk[3];
            ijk[axis] = side * n;
            ijk[u] = s + ds;
            ijk[v] = t + dt;
            return vertex(ijk[0], ijk[1], ijk[2]);
          };
          const uint32_t q0 = corner(0, 0), q1 = corner(1, 0), q2 = corner(1, 1), q3 = corner(0, 1);
          if ((s + t + axis) % 2 == 0) {
            m.triangles.push_back({q0, q1, q2});
            m.triangles.push_back({q0, q2, q3});
          } else {
            m.triangles.push_back({q0, q1, q3});
            m.triangles.push_back({q1, q2, q3});
          }
        }
    }
  return m;
}

SurfaceMesh octahedron(double scale, Vec3 c) {
  SurfaceMesh m;
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) {
      Vec3 p = c;
      p[a] += s * scale;
      m.vertices.push_back(p);  // index 2a (+) and 2a+1 (-)
    }
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        Tri t{static_cast<uint32_t>(sx), static_cast<uint32_t>(2 + sy), static_cast<uint32_t>(4 + sz)};
        if ((sx + sy + sz) % 2 == 1) std::swap(t[1], t[2]);  // an odd number of mirrors reverses
        m.triangles.push_back(t);
      }
  return m;
}

SurfaceMesh sphere(int levels, double radius, Vec3 centre) {
  SurfaceMesh m = octahedron(1);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto [it, fresh] = mid.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<uint32_t>(m.vertices.size()));
      if (fresh) m.vertices.push_back(0.5 * (m.vertices[a] + m.vertices[b]));
      return it->second;
    };
    std::vector<Tri> next;
    for (const Tri& t : m.triangles) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  for (Vec3& p : m.vertices) p = centre + (radius / norm(p)) * p;
  return m;
}

SurfaceMesh torus(int n, int m_, double R, double r) {
  SurfaceMesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m_; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m_;
      m.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>((i % n) * m_ + (j % m_)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m_; ++j) {
      // (u, v) counter-clockwise is outward: d/du x d/dv points away from the tube's core.
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

SurfaceMesh two_pyramids_sharing_apex() {
  SurfaceMesh m;
  m.vertices.push_back({0, 0, 0});  // the shared apex
  for (double z : {1.0, -1.0}) {
    const uint32_t base = static_cast<uint32_t>(m.vertices.size());
    m.vertices.push_back({1, 0, z});
    m.vertices.push_back({0, 1, z});
    m.vertices.push_back({-1, 0, z});
    m.vertices.push_back({0, -1, z});
    for (uint32_t k = 0; k < 4; ++k) m.triangles.push_back({0, base + k, base + (k + 1) % 4});
    m.triangles.push_back({base, base + 2, base + 1});  // the square base as two triangles
    m.triangles.push_back({base, base + 3, base + 2});
  }
  return m;
}

SurfaceMesh projective_plane() {
  SurfaceMesh m;
  // Made-up coordinates in general position: the complex cannot be embedded, only the combinatorics matter.
  m.vertices = {{0, 0, 0}, {1, 0.1, 0.2}, {0.3, 1, 0.1}, {0.2, 0.4, 1}, {-0.7, 0.5, 0.3}, {0.6, -0.8, 0.5}};
  const int t[10][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                        {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  for (const auto& tri : t)
    m.triangles.push_back({static_cast<uint32_t>(tri[0]), static_cast<uint32_t>(tri[1]), static_cast<uint32_t>(tri[2])});
  return m;
}

SurfaceMesh concat(const std::vector<SurfaceMesh>& parts) {
  SurfaceMesh all;
  for (const SurfaceMesh& p : parts) {
    const uint32_t off = static_cast<uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const Tri& t : p.triangles) all.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  }
  return all;
}

SurfaceMesh reversed(SurfaceMesh m) {
  for (Tri& t : m.triangles) flip_triangle(t);
  return m;
}

SurfaceObject object_of(const SurfaceMesh& m, const std::string& file) {
  std::vector<SurfaceObject> objs = split_components(file, m);
  if (objs.size() != 1) throw std::logic_error("fixture is not one component");
  return objs[0];
}

}  // namespace hexref::fixtures
