// Checks for meshes whose domain is not a box (`hexref check` on other meshers' output, e.g. a sphere).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "invariants/mesh_invariants.h"
#include "quality/hex_volume.h"

namespace hexref {

namespace {

// The faces used by exactly one hex, in that hex's outward orientation.
std::vector<std::array<uint32_t, 4>> single_faces(const HexMesh& mesh, std::map<std::array<uint32_t, 4>, int>& count) {
  std::map<std::array<uint32_t, 4>, std::array<uint32_t, 4>> cyclic;
  for (const Hex& h : mesh.hexes)
    for (int f = 0; f < 6; ++f) {
      std::array<uint32_t, 4> c, k;
      for (int i = 0; i < 4; ++i) c[i] = h[kHexFaces[f][i]];
      k = c;
      std::sort(k.begin(), k.end());
      if (count[k]++ == 0) cyclic[k] = c;
    }
  std::vector<std::array<uint32_t, 4>> out;
  for (const auto& [k, n] : count)
    if (n == 1) out.push_back(cyclic[k]);
  return out;
}

}  // namespace

InvariantReport check_closed_boundary(const HexMesh& mesh) {
  InvariantReport r{"I-CONF", "every face is shared by at most two hexes and the faces used once form a closed, consistently oriented quad surface", 0, 0, {}};
  std::map<std::array<uint32_t, 4>, int> count;
  const auto boundary = single_faces(mesh, count);
  for (const auto& [k, n] : count) {
    ++r.checked;
    if (n > 2)
      r.add_violation(-1, "face (" + std::to_string(k[0]) + " " + std::to_string(k[1]) + " " + std::to_string(k[2]) + " " +
                              std::to_string(k[3]) + ") is used by " + std::to_string(n) + " hexes");
  }
  // Closed and oriented: every directed boundary edge appears once, and its reverse once.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& q : boundary)
    for (int i = 0; i < 4; ++i) ++directed[{q[i], q[(i + 1) % 4]}];
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1)
      r.add_violation(-1, "boundary edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
                              ") is not shared by exactly two oppositely oriented boundary faces");
  }
  return r;
}

double enclosed_volume(const HexMesh& mesh) {
  std::map<std::array<uint32_t, 4>, int> count;
  const auto boundary = single_faces(mesh, count);
  // (1/3) of the flux of x through the bilinear boundary faces: exact with 2x2 Gauss points (degree <= 2).
  static const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (const auto& q : boundary) {
    const Vec3 a = mesh.vertices[q[0]], b = mesh.vertices[q[1]], c = mesh.vertices[q[2]], d = mesh.vertices[q[3]];
    for (double s : g)
      for (double t : g) {
        const Vec3 x = (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
        const Vec3 xs = (1 - t) * (b - a) + t * (c - d), xt = (1 - s) * (d - a) + s * (c - b);
        v += dot(x, cross(xs, xt)) / 4;
      }
  }
  return v / 3;
}

InvariantReport check_volume_enclosed(const HexMesh& mesh, double relative_tolerance) {
  InvariantReport r{"I-VOL", "hex volumes sum to the volume enclosed by the mesh's boundary", 0, 0, {}};
  double sum = 0;
  for (const Hex& h : mesh.hexes) sum += hex_volume(mesh.vertices, h);
  r.checked = static_cast<int64_t>(mesh.hexes.size());
  const double expected = enclosed_volume(mesh);
  if (!(std::abs(sum - expected) <= relative_tolerance * std::abs(expected))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "sum %.17g, enclosed %.17g", sum, expected);
    r.add_violation(-1, buf);
  }
  return r;
}

bool boundary_on_box(const HexMesh& mesh, const Box3& box) {
  std::map<std::array<uint32_t, 4>, int> count;
  for (const auto& q : single_faces(mesh, count)) {
    bool on = false;
    for (int axis = 0; axis < 3 && !on; ++axis)
      for (double plane : {box.lo[axis], box.hi[axis]})
        on |= std::all_of(q.begin(), q.end(), [&](uint32_t v) { return mesh.vertices[v][axis] == plane; });
    if (!on) return false;
  }
  return true;
}

}  // namespace hexref
