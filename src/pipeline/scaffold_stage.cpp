#include "pipeline/scaffold_stage.h"

#include "core/error.h"
#include "report/json_values.h"
#include "scaffold/block_shaping.h"
#include "scaffold/build_scaffold.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/scaffold_output.h"

namespace hexref {

namespace {

// The cuboid start (S22) in the scaffold's terms: one hex, the box.
scaffold::VoronoiScaffold cuboid_scaffold(const Box3& box) {
  scaffold::VoronoiScaffold s;
  const scaffold::ConvexPolytope p = scaffold::box_polytope(box);
  s.scaffold.points = p.vertices;
  s.scaffold.hexes = {Hex{0, 1, 2, 3, 4, 5, 6, 7}};
  s.scaffold.cell = {0};
  s.invariants = {scaffold::check_scaffold_hexes(s.scaffold), scaffold::check_scaffold_conformity(s.scaffold, box),
                  scaffold::check_scaffold_jacobians(s.scaffold), scaffold::check_scaffold_volume(s.scaffold, box)};
  return s;
}

}  // namespace

std::shared_ptr<const HexScaffold> voronoi_blocks(const PipelineInput& pin, nlohmann::json& section, int max_sites,
                                                  const std::function<void(const std::string&)>& progress) {
  scaffold::ScaffoldOptions options;
  options.max_sites = max_sites;
  if (progress) options.progress = [&](const std::string& line) { progress("voronoi scaffold: " + line); };
  const scaffold::VoronoiScaffold s = scaffold::build_voronoi_scaffold(pin.objects, pin.domain, options);
  section = scaffold::scaffold_json(s);
  for (const auto& r : s.invariants)
    if (!r.ok()) throw Error(ErrorKind::ScaffoldFailed, "the Voronoi scaffold fails " + r.id + ": " + r.description);
  const scaffold::MeshingBlocks m = scaffold::meshing_blocks(s.scaffold, pin.domain, progress);
  section["rounded_jacobians"] = invariant_json(m.rounded_jacobians);
  if (!m.rounded_jacobians.ok())
    throw Error(ErrorKind::ScaffoldFailed, "the Voronoi scaffold rounded to doubles has " +
                                               std::to_string(m.rounded_jacobians.violations) +
                                               " hexes with a non-positive corner (I-JAC)");
  section["block_shaping"] = {{"target", scaffold::kBlockShapingTarget},
                              {"sweeps", m.shaping.sweeps},
                              {"moves", m.shaping.moves},
                              {"blocks_below_target_before", m.shaping.blocks_below_target_before},
                              {"blocks_below_target_after", m.shaping.blocks_below_target_after},
                              {"min_quality_before", m.shaping.min_quality_before},
                              {"min_quality_after", m.shaping.min_quality_after}};
  section["shaped_jacobians"] = invariant_json(m.shaped_jacobians);
  if (!m.shaped_jacobians.ok())  // scaffold-failed: auto falls back to the cuboid
    throw Error(ErrorKind::ScaffoldFailed, "the shaped Voronoi scaffold has " + std::to_string(m.shaped_jacobians.violations) +
                                               " block(s) not certified valid (I-JAC; " +
                                               m.shaped_jacobians.examples.front().detail + ")");
  section["block_quality"] = invariant_json(m.quality);
  if (!m.quality.ok())
    throw Error(ErrorKind::ScaffoldFailed, "the Voronoi scaffold has " + std::to_string(m.quality.violations) +
                                               " block(s) too flat to subdivide (I-SCAF-SJ; " +
                                               m.quality.examples.front().detail + ")");
  return std::make_shared<HexScaffold>(blocks_of(m.blocks));
}

ScaffoldOnly scaffold_only(const PipelineInput& pin, bool voronoi) {
  const scaffold::VoronoiScaffold s = voronoi ? scaffold::build_voronoi_scaffold(pin.objects, pin.domain)
                                              : cuboid_scaffold(pin.domain);
  ScaffoldOnly out;
  out.section = voronoi ? scaffold::scaffold_json(s)
                        : nlohmann::json{{"mode", "cuboid"}, {"cells", 1}, {"scaffold_hexes", 1}, {"ok", s.ok()}};
  if (!voronoi) {
    nlohmann::json inv = nlohmann::json::array();
    for (const auto& r : s.invariants) inv.push_back(invariant_json(r));
    out.section["invariants"] = inv;
  }
  // What is returned is what the meshing would use: the blocks rounded and shaped, each certified valid.
  out.blocks = scaffold::to_hex_mesh(s.scaffold);
  out.ok = s.ok();
  if (voronoi && out.ok) {
    const scaffold::MeshingBlocks m = scaffold::meshing_blocks(s.scaffold, pin.domain, {});
    out.section["rounded_jacobians"] = invariant_json(m.rounded_jacobians);
    out.section["shaped_jacobians"] = invariant_json(m.shaped_jacobians);
    out.ok = m.rounded_jacobians.ok() && m.shaped_jacobians.ok();
    out.blocks = m.blocks;
  }
  out.cell = s.scaffold.cell;
  for (int32_t c : s.scaffold.cell) out.object.push_back(voronoi ? s.sites[c].object + 1 : 0);
  out.sites = s.sites.size();
  out.cells = voronoi ? s.diagram.cells.size() : size_t{1};
  out.hexes = s.scaffold.hexes.size();
  out.points = s.scaffold.points.size();
  out.invariants = s.invariants;
  return out;
}

}  // namespace hexref
