#include "core/parallel.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>

#include "exact/hex_validity.h"
#include "invariants/mesh_invariants.h"
#include "quality/jacobian.h"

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

std::string parameter_text(const std::array<double, 3>& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(u, v, w) = (%.17g, %.17g, %.17g)", t[0], t[1], t[2]);
  return buf;
}

// Where and how the certificate failed, for a violation's detail.
std::string certificate_text(const HexMesh& mesh, size_t e) {
  const exact::HexCertificate c = exact::certify_hex(hex_points(mesh, e));
  char det[64];
  std::snprintf(det, sizeof det, "%.17g", c.witness_det);
  const std::string hex = "hex " + std::to_string(e) + ": ";
  switch (c.validity) {
    case exact::HexValidity::InvalidCorner:
      return hex + "det J = " + det + " <= 0 at corner " + std::to_string(c.corner) + " " +
             point_text(mesh.vertices[mesh.hexes[e][c.corner]]) + " (invalid-corner)";
    case exact::HexValidity::InvalidInterior:
      return hex + "every corner positive, det J = " + det + " <= 0 inside at " + parameter_text(c.witness) +
             " (invalid-interior)";
    case exact::HexValidity::Degenerate:
      return hex + "det J not separated from 0 at the subdivision bound (degenerate)";
    case exact::HexValidity::Valid: break;
  }
  return hex + "valid";
}

// A position's hash; equal positions (as doubles: -0 == +0) hash equal.
uint64_t position_hash(const Vec3& p) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < 3; ++i) {
    const double c = p[i] + 0.0;  // -0 becomes +0
    uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    h = (h ^ bits) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return h;
}

// The vertices that share their position with another, ascending: an open-addressing table of one slot per
// distinct position seen (one pass, no sort of all vertices).
std::vector<uint32_t> vertices_with_twins(const std::vector<Vec3>& vertices) {
  size_t capacity = 16;
  while (capacity < 2 * vertices.size()) capacity *= 2;
  std::vector<uint32_t> slot(capacity, UINT32_MAX);
  std::vector<char> twin(vertices.size(), 0);
  for (size_t v = 0; v < vertices.size(); ++v)
    for (size_t s = position_hash(vertices[v]) & (capacity - 1);; s = (s + 1) & (capacity - 1)) {
      if (slot[s] == UINT32_MAX) {
        slot[s] = static_cast<uint32_t>(v);
        break;
      }
      if (vertices[slot[s]] == vertices[v]) {
        twin[slot[s]] = twin[v] = 1;
        break;
      }
    }
  std::vector<uint32_t> out;
  for (size_t v = 0; v < vertices.size(); ++v)
    if (twin[v]) out.push_back(static_cast<uint32_t>(v));
  return out;
}

}  // namespace

InvariantReport jacobian_report(const HexMesh& mesh, const HexCertificates& certificates) {
  InvariantReport r{"I-JAC",
                    "det J > 0 on the whole of every hex (exact Bernstein certificate, exact/hex_validity.h)", 0, 0, {}};
  r.checked = static_cast<int64_t>(mesh.hexes.size());
  for (size_t e = 0; e < certificates.validity.size(); ++e) {
    if (certificates.valid(e)) continue;
    const bool described = r.examples.size() < InvariantReport::kMaxExamples;
    if (certificates.validity[e] == kMissingVertex)
      r.add_violation(static_cast<int64_t>(e), "hex " + std::to_string(e) + ": vertex id out of range");
    else
      r.add_violation(static_cast<int64_t>(e), described ? certificate_text(mesh, e) : std::string());
  }
  return r;
}

InvariantReport check_jacobians(const HexMesh& mesh) { return jacobian_report(mesh, certify_hexes(mesh)); }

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
  // Only vertices with a twin can be reported; sorted as all vertices would be, equal positions stay adjacent
  // and in the same order, so the violations are those of a sort of every vertex.
  std::vector<uint32_t> order = vertices_with_twins(mesh.vertices);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return lex_less(mesh.vertices[a], mesh.vertices[b]) || (mesh.vertices[a] == mesh.vertices[b] && a < b);
  });
  r.checked = static_cast<int64_t>(mesh.vertices.size());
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
