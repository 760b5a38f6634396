#include "core/parallel.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>

#include "exact/predicates.h"
#include "invariants/mesh_invariants.h"

namespace hexref {

namespace {
std::string point_text(const Vec3& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g)", p.x, p.y, p.z);
  return buf;
}
bool ids_valid(const HexMesh& mesh, const Hex& h) {
  for (uint32_t v : h)
    if (v >= mesh.vertices.size()) return false;
  return true;
}
}  // namespace

std::vector<int8_t> nonpositive_corners(const HexMesh& mesh) {
  std::vector<int8_t> bad_corner(mesh.hexes.size(), -1);
  parallel_for(IndexRange(0, mesh.hexes.size(), 1024), [&](const IndexRange& b) {
    for (size_t e = b.begin(); e != b.end(); ++e) {
      const Hex& h = mesh.hexes[e];
      if (!ids_valid(mesh, h)) { bad_corner[e] = 8; continue; }
      for (int c = 0; c < 8; ++c) {
        const auto& n = kCornerNeighbours[c];
        if (exact::orient3d(mesh.vertices[h[c]], mesh.vertices[h[n[0]]], mesh.vertices[h[n[1]]],
                            mesh.vertices[h[n[2]]]) != Sign::Positive) {
          bad_corner[e] = static_cast<int8_t>(c);
          break;
        }
      }
    }
  });
  return bad_corner;
}

InvariantReport jacobian_report(const HexMesh& mesh, const std::vector<int8_t>& bad_corner) {
  InvariantReport r{"I-JAC", "every corner Jacobian determinant of every hex is positive (exact orient3d)", 0, 0, {}};
  r.checked = static_cast<int64_t>(mesh.hexes.size());
  for (size_t e = 0; e < bad_corner.size(); ++e)
    if (bad_corner[e] >= 0)
      r.add_violation(static_cast<int64_t>(e), bad_corner[e] == 8 ? "hex " + std::to_string(e) + ": vertex id out of range"
                                               : "hex " + std::to_string(e) + " corner " + std::to_string(bad_corner[e]) +
                                                     " at " + point_text(mesh.vertices[mesh.hexes[e][bad_corner[e]]]) +
                                                     ": determinant <= 0");
  return r;
}

InvariantReport check_jacobians(const HexMesh& mesh) { return jacobian_report(mesh, nonpositive_corners(mesh)); }

InvariantReport check_hex_vertices(const HexMesh& mesh) {
  InvariantReport r{"I-HEX8", "every hex has 8 distinct, valid vertex ids", 0, 0, {}};
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    ++r.checked;
    Hex h = mesh.hexes[e];
    std::sort(h.begin(), h.end());
    if (!ids_valid(mesh, h) || std::adjacent_find(h.begin(), h.end()) != h.end())
      r.add_violation(static_cast<int64_t>(e), "hex " + std::to_string(e) + " repeats a vertex or names a missing one");
  }
  return r;
}

InvariantReport check_duplicate_vertices(const HexMesh& mesh) {
  InvariantReport r{"I-DUP", "no two vertices have identical coordinates", 0, 0, {}};
  std::vector<uint32_t> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return lex_less(mesh.vertices[a], mesh.vertices[b]) || (mesh.vertices[a] == mesh.vertices[b] && a < b);
  });
  r.checked = static_cast<int64_t>(order.size());
  for (size_t i = 1; i < order.size(); ++i)
    if (mesh.vertices[order[i]] == mesh.vertices[order[i - 1]])
      r.add_violation(order[i], "vertices " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) + " at " +
                                    point_text(mesh.vertices[order[i]]));
  return r;
}

InvariantReport check_unreferenced_vertices(const HexMesh& mesh) {
  InvariantReport r{"I-UNREF", "every vertex is used by at least one hex", 0, 0, {}};
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h)
      if (v < used.size()) used[v] = true;
  r.checked = static_cast<int64_t>(used.size());
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) r.add_violation(static_cast<int64_t>(v), "vertex " + std::to_string(v) + " at " + point_text(mesh.vertices[v]));
  return r;
}

InvariantReport check_regions(const HexMesh& mesh, int objects) {
  InvariantReport r{"I-LAB", "every hex has exactly one region in [0, objects]", 0, 0, {}};
  r.checked = static_cast<int64_t>(mesh.hexes.size());
  if (mesh.region.size() != mesh.hexes.size()) {
    r.add_violation(-1, "region array has " + std::to_string(mesh.region.size()) + " entries for " +
                            std::to_string(mesh.hexes.size()) + " hexes");
    return r;
  }
  for (size_t e = 0; e < mesh.region.size(); ++e)
    if (mesh.region[e] < 0 || mesh.region[e] > objects)
      r.add_violation(static_cast<int64_t>(e), "hex " + std::to_string(e) + " has region " + std::to_string(mesh.region[e]));
  return r;
}

InvariantReport check_hanging_nodes(const HexMesh& mesh, double relative_tolerance) {
  InvariantReport r{"I-HANG", "every hanging node lies at its constraint (edge midpoint or face centre)", 0, 0, {}};
  double scale = 0;
  for (const Vec3& p : mesh.vertices) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  for (const HangingNode& h : mesh.hanging) {
    ++r.checked;
    Vec3 target;
    for (int i = 0; i < h.kind; ++i) target += mesh.vertices[h.masters[i]];
    target = (1.0 / h.kind) * target;
    if (norm(target - mesh.vertices[h.vertex]) > relative_tolerance * scale)
      r.add_violation(h.vertex, "hanging vertex " + std::to_string(h.vertex) + " at " + point_text(mesh.vertices[h.vertex]) +
                                    " is off its constraint " + point_text(target));
  }
  return r;
}

}  // namespace hexref
