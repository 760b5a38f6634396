// A box as a closed surface object, for tests that need a simple solid.
#pragma once
#include <array>

#include "core/surface.h"

namespace hexref::testing {

// The box lo..hi as 12 outward triangles.
inline SurfaceObject box_object(const Vec3& lo, const Vec3& hi) {
  SurfaceObject o;
  o.file = "box";
  for (int c = 0; c < 8; ++c) o.mesh.vertices.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  const std::array<std::array<uint32_t, 4>, 6> quads = {
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& q : quads) {
    o.mesh.triangles.push_back({q[0], q[1], q[2]});
    o.mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  for (size_t t = 0; t < o.mesh.triangles.size(); ++t) o.source_triangle.push_back(static_cast<int64_t>(t));
  for (size_t v = 0; v < o.mesh.vertices.size(); ++v) o.source_vertex.push_back(static_cast<int64_t>(v));
  return o;
}

}  // namespace hexref::testing
