#include "pipeline/mesh_report.h"

#include <cmath>
#include <map>

#include "report/json_values.h"

namespace hexref {

namespace {
// The input's creases to the mesh's interface edges (features/crease_distance.h); *_tau: in units of tau_r.
nlohmann::json crease_distance_json(const MeshResult& result) {
  const CreaseDistance& d = result.crease_distance;
  const double tau = result.tolerance.rounded;
  return {{"samples", d.samples}, {"mean", d.mean}, {"max", d.max}, {"mean_tau", tau > 0 ? d.mean / tau : 0.0},
          {"max_tau", tau > 0 ? d.max / tau : 0.0}, {"over_tau", d.over_tau}};
}

// Parts thinner than a cell (subdivide/thin_parts.h), present when I-IFACE failed at the deepest level.
nlohmann::json thin_parts_json(const ThinPartsResult& t, int64_t snaps) {
  nlohmann::json spots = nlohmann::json::array();
  for (const ThinSpot& s : t.spots)
    spots.push_back({{"object", s.object + 1}, {"kind", s.wall ? "wall" : "gap"}, {"at", vec3_json(s.at)},
                     {"width", s.width}, {"edges", s.edges}});
  nlohmann::json attempts = nlohmann::json::array();
  for (const ThinRepairAttempt& a : t.attempts)
    attempts.push_back({{"levels", a.levels}, {"snapped_into", a.walls ? "walls" : "gaps"}, {"corners", a.snapped}, {"euler", a.euler},
                        {"inverted_pieces", a.inverted_pieces}, {"kept", a.kept}});
  // Here rather than in `subdivision`, so that runs without thin parts keep their reports (golden/).
  return {{"edges", t.edges}, {"wall_edges", t.wall_edges}, {"leaf_edge", t.leaf_edge}, {"thin_part_snaps", snaps},
          {"repair_attempts", attempts}, {"repaired", t.repaired}, {"spots", spots}};
}
}  // namespace

namespace {

// The worst hex and what holds each corner (smooth/worst_hex.h): where a user looks first when the minimum is low.
nlohmann::json worst_hex_json(const WorstHex& w) {
  if (w.hex < 0) return nullptr;
  nlohmann::json corners = nlohmann::json::array();
  for (int k = 0; k < 8; ++k) corners.push_back({{"vertex", w.vertices[k]}, {"held_by", w.held_by[k]}});
  return {{"hex", w.hex}, {"scaled_jacobian", w.scaled_jacobian}, {"region", w.region}, {"level", w.level},
          {"centre", {w.centre.x, w.centre.y, w.centre.z}}, {"corners", corners}, {"summary", w.summary()}};
}

}  // namespace

nlohmann::json mesh_report_json(const LoadedInput& input, const std::vector<std::string>& read_notes,
                                const MeshResult& result, const nlohmann::json& parameters) {
  nlohmann::json report;
  report["hexref_version"] = HEXREF_VERSION;
  report["input"] = objects_json(input, read_notes);
  nlohmann::json p = parameters;
  p["tolerance"] = result.tolerance.requested;
  p["tolerance_rounded"] = result.tolerance.rounded;
  p["tolerance_relative"] = result.tolerance.relative;
  p["levels"] = result.tolerance.levels;
  p["levels_raised"] = result.levels_raised;
  if (result.levels_raised) p["levels_raised_because"] = result.raise_reason;
  if (!result.raise_skipped.empty()) p["levels_not_raised_because"] = result.raise_skipped;
  if (result.refinement.local()) {  // local_refinement.h: where the boundary cells went deeper
    const RefinementRequests& r = result.refinement;
    nlohmann::json objects = nlohmann::json::array(), spots = nlohmann::json::array();
    for (size_t k = 0; k < r.object.size(); ++k)
      if (r.object_extra(int(k)) > r.everywhere) objects.push_back({{"object", k + 1}, {"extra_levels", r.object_extra(int(k))}});
    for (const RefinementRequests::Spot& spot : r.spots)
      spots.push_back({{"cell", {vec3_json(spot.box.lo), vec3_json(spot.box.hi)}}, {"extra_levels", spot.extra}});
    p["refined_locally"] = {{"finest_levels", result.finest_levels},
                             {"extra_levels_everywhere", r.everywhere},
                             {"objects", objects},
                             {"spots", spots},
                             {"boundary_leaves_per_level", result.tree.boundary_leaves_per_level},
                             {"boundary_leaves_deepened", result.tree.boundary_deepened}};
  }
  if (result.scaffold_blocks > 1 || p.value("scaffold", "cuboid") != "cuboid") {
    p["scaffold_blocks"] = result.scaffold_blocks;
    p["block_levels"] = result.block_levels;  // lattice levels inside each scaffold block
  }
  p["domain"] = {vec3_json(result.domain.lo), vec3_json(result.domain.hi)};
  p["band"] = result.tolerance.rounded;
  report["parameters"] = p;

  std::map<std::string, int64_t> regions;
  for (int32_t r : result.mesh.region) ++regions[std::to_string(r)];
  report["mesh"] = {{"vertices", result.mesh.vertices.size()},
                    {"hexes", result.mesh.hexes.size()},
                    {"hanging_nodes", result.mesh.hanging.size()},
                    {"regions", regions}};
  const auto& t = result.tree;
  const auto& s = result.final_split;
  report["subdivision"] = {{"cells", t.cells},
                           {"leaves", t.leaves},
                           {"boundary_leaves", t.boundary_leaves},
                           {"balance_splits", t.balance_splits},
                           {"leaves_per_level", t.leaves_per_level},
                           {"vertex_classes",
                            {{"vertices", result.classification.vertices},
                             {"in", result.classification.in},
                             {"out", result.classification.out},
                             {"boundary", result.classification.boundary}}},
                           {"plain_cells", s.plain_cells},
                           {"merged_cells", s.merged_cells},
                           {"cut_cells", s.cut_cells},
                           {"pieces", s.pieces},
                           {"hidden_boundary_cells", s.hidden_boundary_cells},
                           {"tunnel_suspects", s.tunnel_suspects},
                           {"bridge_flips", s.bridge_flips},
                           {"bridges_kept", s.bridges_kept},
                           {"snapped_corners", s.snapped_corners},
                           {"centre_retries", s.centre_retries},
                           {"inverted_pieces", s.inverted_pieces},
                           {"inverted_piece_cases", s.inverted_piece_cases},
                           {"mc33_cases", s.cases}};
  if (result.thin_parts.diagnosed) report["thin_parts"] = thin_parts_json(result.thin_parts, s.thin_part_snaps);
  const auto& tr = result.transitions;  // --transitions templates (spec/transitions.md); zeros otherwise
  report["transitions"] = {{"mode", tr.used ? "templates" : "hanging"},
                           {"templates", tr.templates},
                           {"refinements", tr.refinements},
                           {"refined_cells", tr.refined_cells},
                           {"rounds", tr.rounds},
                           {"min_template_scaled_jacobian", tr.templates ? tr.min_template_scaled_jacobian : 0.0}};
  report["quality"] = {{"inverted", result.inverted},
                       {"validity", validity_json(result.quality)},
                       {"min_scaled_jacobian", result.min_scaled_jacobian},
                       {"mean_scaled_jacobian", result.mean_scaled_jacobian},
                       {"max_condition", std::isfinite(result.max_condition) ? nlohmann::json(result.max_condition)
                                                                              : nlohmann::json("inf")},
                       {"max_edge_ratio", std::isfinite(result.quality.max_edge_ratio)
                                              ? nlohmann::json(result.quality.max_edge_ratio)
                                              : nlohmann::json("inf")},
                       {"scaled_jacobian_histogram", result.quality.histogram},
                       {"scaled_jacobian_below_zero", result.quality.below_zero},
                       {"worst_hex", worst_hex_json(result.worst_hex)}};
  report["features"] = {{"vertices_sampled", result.features.vertices_sampled},
                        {"edge_vertices", result.features.edge_vertices},
                        {"corner_vertices", result.features.corner_vertices},
                        {"creases", result.capture.creases},
                        {"creases_captured", result.capture.creases_captured},
                        {"crease_vertices_moved", result.capture.vertices_moved},
                        {"crease_moves_refused", result.capture.moves_refused},
                        {"crease_distance", crease_distance_json(result)}};
  const SmoothStats& sm = result.smoothing;
  report["smoothing"] = {{"steps_requested", sm.steps_requested},
                         {"steps_performed", sm.steps_performed},
                         {"moves_undone", sm.moves_undone},
                         {"gate_rounds", sm.gate_rounds},
                         {"vertices",
                          {{"interface", sm.interface_vertices}, {"crease", sm.crease_vertices},
                           {"fixed_feature", sm.fixed_feature_vertices}, {"volume", sm.volume_vertices},
                           {"box", sm.box_vertices}, {"hanging", sm.hanging_vertices},
                           {"held_template", sm.held_vertices}}},
                         {"feature_corners_snapped", sm.corners_snapped},
                         {"feature_corner_snaps_refused", sm.corner_snaps_refused},
                         {"min_scaled_jacobian_before", sm.min_scaled_jacobian_before},
                         {"min_scaled_jacobian_after", sm.min_scaled_jacobian_after},
                         {"mean_scaled_jacobian_before", sm.mean_scaled_jacobian_before},
                         {"mean_scaled_jacobian_after", sm.mean_scaled_jacobian_after},
                         {"hanging_reset_inverted", sm.hanging_reset_inverted}};
  const OptimiseStats& op = result.optimisation;
  report["optimisation"] = {{"sweeps_performed", op.sweeps_performed}, {"vertices_visited", op.vertices_visited},
                            {"moves_kept", op.moves_kept}, {"min_scaled_jacobian_before", op.min_scaled_jacobian_before},
                            {"min_scaled_jacobian_after", op.min_scaled_jacobian_after}};
  const LiftStats& lift = result.lift;
  report["lift"] = {{"rounds_performed", lift.rounds_performed}, {"moves_kept", lift.moves_kept},
                    {"group_moves_kept", lift.group_moves_kept}, {"capped_moves_kept", lift.capped_moves_kept},
                    {"min_scaled_jacobian_before", lift.min_scaled_jacobian_before},
                    {"min_scaled_jacobian_after", lift.min_scaled_jacobian_after}};
  if (p.value("pillow", "off") != "off") {
    const PillowStats& pw = result.pillow;
    report["pillow"] = {{"applied", pw.applied}, {"interface_vertices", pw.interface_vertices},
                        {"copies", pw.copies}, {"layer_hexes", pw.layer_hexes}, {"halvings", pw.halvings},
                        {"smallest_alpha", pw.smallest_alpha}};
    if (!pw.applied) report["pillow"]["not_applied_because"] = pw.not_applied_because;
  }
  const DistanceFitStats& fit = result.distance_fit;
  report["distance_fit"] = {{"passes_performed", fit.passes_performed}, {"far_before", fit.far_before},
                            {"far_after", fit.far_after}, {"moves_full", fit.moves_full},
                            {"moves_partial", fit.moves_partial}, {"moves_group", fit.moves_group},
                            {"max_distance_before", fit.max_distance_before},
                            {"max_distance_after", fit.max_distance_after}};
  const CreaseFitStats& crease = result.crease_fit;
  report["crease_fit"] = {{"rounds_performed", crease.rounds_performed}, {"passes_performed", crease.passes_performed},
                          {"samples", crease.samples}, {"optimiser_moves", crease.optimiser_moves},
                          {"min_scaled_jacobian_before", crease.min_scaled_jacobian_before},
                          {"min_scaled_jacobian_after", crease.min_scaled_jacobian_after},
                          {"far_before", crease.far_before}, {"far_after", crease.far_after},
                          {"moves_full", crease.moves_full}, {"moves_partial", crease.moves_partial}};
  const BoundaryMergeStats& bm = result.boundary_merge;
  report["boundary_merge"] = {{"enabled", false}};
  if (bm.enabled)
    report["boundary_merge"] = {{"enabled", true}, {"candidates", bm.candidates}, {"merged", bm.merged},
                              {"skipped_adjacent", bm.skipped_adjacent}, {"refused_feature", bm.refused_feature},
                              {"refused_inverted", bm.refused_inverted}, {"refused_quality", bm.refused_quality},
                              {"refused_distance", bm.refused_distance}, {"hanging_added", bm.hanging_added},
                              {"max_angle_merged", bm.max_angle_merged}, {"volume_moved", bm.volume_moved},
                              {"min_scaled_jacobian_before", bm.min_scaled_jacobian_before},
                              {"min_scaled_jacobian_after", bm.min_scaled_jacobian_after}};
  nlohmann::json volumes = nlohmann::json::array();
  for (const auto& v : result.region_volumes)
    volumes.push_back({{"region", v.region}, {"mesh", v.mesh}, {"exact", v.exact},
                       {"relative_error", v.exact != 0 ? (v.mesh - v.exact) / v.exact : 0.0}});
  report["accuracy"] = {{"max_distance_mesh_to_surface", result.max_distance_mesh_to_surface},
                        {"max_distance_surface_to_mesh", result.max_distance_surface_to_mesh},
                        {"region_volumes", volumes}};
  nlohmann::json interfaces = nlohmann::json::array();
  for (const auto& i : result.interfaces)
    interfaces.push_back({{"object", i.object + 1}, {"quads", i.faces}, {"vertices", i.vertices}, {"edges", i.edges},
                          {"euler", i.euler}, {"components", i.components}, {"manifold", i.manifold}});
  report["interfaces"] = interfaces;
  nlohmann::json inv = nlohmann::json::array();
  for (const auto& r : result.invariants) inv.push_back(invariant_json(r));
  report["invariants"] = inv;
  nlohmann::json timings;
  double total = 0;
  for (const auto& st : result.timings) {
    timings[st.stage] = st.seconds;
    total += st.seconds;
  }
  timings["total"] = total;
  report["timings_s"] = timings;
  return report;
}

}  // namespace hexref
