#include "report/oracle_json.h"

#include "quality/jacobian.h"
#include "report/json_values.h"

namespace hexref {

namespace {

nlohmann::json summary_json(const std::string& file, const MeshSummary& s, bool surfaces) {
  nlohmann::json j = {{"file", file}, {"hexes", s.hexes}, {"vertices", s.vertices}, {"hanging_nodes", s.hanging},
                      {"ok", s.check.ok()}, {"inverted", s.jacobians.inverted},
                      {"min_scaled_jacobian", s.jacobians.min_scaled_jacobian},
                      {"mean_scaled_jacobian", s.jacobians.mean_scaled_jacobian},
                      {"validity", validity_json(s.jacobians)}};
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& r : s.regions) {
    nlohmann::json x = {{"region", r.region}, {"mesh", r.mesh}};
    if (surfaces) x["exact"] = r.exact, x["error"] = r.mesh - r.exact;
    regions.push_back(x);
  }
  j["regions"] = regions;
  if (surfaces)
    j["distances"] = {{"mesh_to_surface", s.check.max_distance_mesh_to_surface},
                      {"surface_to_mesh", s.check.max_distance_surface_to_mesh},
                      {"tolerance", s.check.tolerance}};
  nlohmann::json inv = nlohmann::json::array();
  for (const auto& r : s.check.invariants) inv.push_back(invariant_json(r));
  j["invariants"] = inv;
  return j;
}

}  // namespace

nlohmann::json check_json(const std::string& file, const HexMesh& mesh, const CheckMeshResult& result, bool with_surfaces) {
  nlohmann::json j;
  j["mesh"] = {{"file", file}, {"vertices", mesh.vertices.size()}, {"hexes", mesh.hexes.size()},
               {"hanging_nodes", mesh.hanging.size()}};
  j["ok"] = result.ok();
  j["strict"] = result.strict;
  j["warnings"] = result.warnings();
  j["domain"] = {{"box", {vec3_json(result.domain.lo), vec3_json(result.domain.hi)}},
                 {"checked_as_box", result.box_domain}};
  // For benchmarks comparing meshers (tools/bench); from I-JAC's certificates, each hex certified once.
  const JacobianSummary q = result.certificates.validity.size() == mesh.hexes.size()
                                ? summarize_jacobians(mesh, result.certificates)
                                : summarize_jacobians(mesh);
  j["quality"] = {{"min_scaled_jacobian", q.min_scaled_jacobian}, {"mean_scaled_jacobian", q.mean_scaled_jacobian},
                  {"inverted", q.inverted}, {"validity", validity_json(q)}};
  if (with_surfaces)
    j["distances"] = {{"tolerance", result.tolerance}, {"surface_tolerance", result.surface_tolerance},
                      {"max_distance_mesh_to_surface", result.max_distance_mesh_to_surface},
                      {"max_distance_surface_to_mesh", result.max_distance_surface_to_mesh}};
  nlohmann::json inv = nlohmann::json::array();
  for (const auto& r : result.invariants) {
    nlohmann::json one = invariant_json(r);
    one["fails"] = r.fails(result.strict);
    inv.push_back(one);
  }
  j["invariants"] = inv;
  return j;
}

nlohmann::json compare_json(const std::string& file_a, const MeshSummary& a, const std::string& file_b,
                            const MeshSummary& b, bool with_surfaces) {
  return {{"a", summary_json(file_a, a, with_surfaces)},
          {"b", summary_json(file_b, b, with_surfaces)},
          {"hex_ratio_a_over_b", b.hexes ? double(a.hexes) / double(b.hexes) : 0.0},
          {"ok", a.check.ok() && b.check.ok()}};
}

}  // namespace hexref
