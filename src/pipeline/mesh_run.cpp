#include "pipeline/mesh_run.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "input/domain.h"
#include "input/validate.h"
#include "pipeline/mesh_report.h"
#include "report/json_values.h"
#include "scaffold/build_scaffold.h"

namespace hexref {

namespace {

std::vector<const SurfaceMesh*> meshes_of(const std::vector<std::pair<std::string, SurfaceMesh>>& surfaces) {
  std::vector<const SurfaceMesh*> meshes;
  for (const auto& s : surfaces) meshes.push_back(&s.second);
  return meshes;
}

std::vector<const SurfaceMesh*> meshes_of(const std::vector<SurfaceObject>& objects) {
  std::vector<const SurfaceMesh*> meshes;
  for (const SurfaceObject& o : objects) meshes.push_back(&o.mesh);
  return meshes;
}

// The resource guard (resource_estimate.h), before validation (which can take long on a big input) and before any
// level-dependent allocation: on the surfaces as read, with the run's own domain and tolerance rules. Without a
// vertex there is nothing to estimate (validation names the empty file).
ResourceEstimate guard_resources(const std::vector<const SurfaceMesh*>& surfaces, const MeshRunOptions& options) {
  if (std::all_of(surfaces.begin(), surfaces.end(), [](const SurfaceMesh* s) { return s->vertices.empty(); }))
    return {};
  const Box3 domain = choose_domain(surfaces, options.domain, options.margin);
  const int levels = requested_tolerance(options.mesh, domain.longest_side()).levels;
  const ResourceEstimate e = estimate_resources(surfaces, domain, levels, options.mesh.split);
  check_memory_estimate(e, options.mesh.max_memory);
  return e;
}

// The report's parameters: what the caller chose (the run adds what it derived, mesh_report.h).
nlohmann::json parameters_json(const MeshRunOptions& options) {
  const MeshOptions& o = options.mesh;
  nlohmann::json p = {
      {"split", o.split == SplitMode::Adaptive ? "adaptive" : "uniform"},
      {"transitions", o.transitions == TransitionMode::Auto      ? "auto"
                      : o.transitions == TransitionMode::Hanging ? "hanging"
                                                                 : "templates"},
      {"check", o.check == CheckLevel::Cheap ? "cheap" : "full"},
      {"scaffold", "cuboid"},
      {"smooth", o.smooth.steps},
      {"smooth_quality", o.smooth.min_quality},
      {"optimise", o.optimise.sweeps},
      {"optimise_target", o.optimise.target},
      {"distance_fit", o.distance_fit.passes},
      {"crease_fit", o.crease_fit.rounds},
      {"lift", o.lift.rounds},
      {"features", o.features.enabled},
      {"feature_capture", o.features.capture},
      {"feature_cos", o.features.cos_sharp},
      {"corner_cos", o.features.cos_corner},
      {"cut_clamp", o.final_split.cut_clamp},
      {"snap_factor", o.snap_factor},
      {"split_tunnels", o.split_tunnels},
      {"merge_interior", o.final_split.merge_interior},
      {"merge_angle", o.boundary_merge.max_angle_degrees},
      {"extra_levels", o.extra_levels},
      {"topology_raise", o.topology_raise},
      {"local_refinement", o.local_refinement},
      {"pillow", !o.pillow.enabled ? "off" : o.pillow.inside && o.pillow.outside ? "both" : o.pillow.inside ? "inside" : "outside"},
      {"thin_part_repair", o.thin_part_repair},
      {"tolerance_rounding", rounding_name(o.rounding)},
      {"max_memory", o.max_memory}};
  if (options.time_limit > 0) p["time_limit"] = options.time_limit;
  if (options.threads > 0) p["threads"] = options.threads;
  return p;
}

nlohmann::json domain_json(const Box3& d) { return {{"lo", vec3_json(d.lo)}, {"hi", vec3_json(d.hi)}}; }

// Auto: the Voronoi scaffold when the box holds two or more side-by-side objects (the paper's case for it) and the
// mesh may keep hanging nodes (--transitions hanging); the conforming templates need the cuboid
// (spec/transitions.md), so with them auto takes the cuboid.
bool wants_voronoi(ScaffoldChoice choice, const PipelineInput& pin, TransitionMode transitions) {
  if (choice != ScaffoldChoice::Auto) return choice == ScaffoldChoice::Voronoi;
  if (transitions != TransitionMode::Hanging) return false;
  const bool nested = std::any_of(pin.nesting_depth.begin(), pin.nesting_depth.end(), [](int d) { return d > 0; });
  return pin.objects.size() >= 2 && !nested;
}

}  // namespace

const char* scaffold_choice_name(ScaffoldChoice choice) {
  switch (choice) {
    case ScaffoldChoice::Auto: return "auto";
    case ScaffoldChoice::Cuboid: return "cuboid";
    case ScaffoldChoice::Voronoi: return "voronoi";
  }
  return "auto";
}

MeshRunResult run_mesh(MeshSource source, const MeshRunOptions& options, const StageProgress& progress) {
  check_mesh_options(options.mesh);  // before any work
  if (options.threads < 0) throw Error(ErrorKind::BadOption, "threads must not be negative (0: all cores)");
  std::optional<ThreadLimit> threads;
  if (options.threads > 0) threads.emplace(options.threads);
  MeshRunResult out;
  if (!source.surfaces.empty()) {
    out.estimate = guard_resources(meshes_of(source.surfaces), options);
    out.input = prepare_objects(std::move(source.surfaces));
  } else {
    out.input = std::move(source.objects);
    out.estimate = guard_resources(meshes_of(out.input.objects), options);
  }
  out.domain = choose_domain(out.input.objects, options.domain, options.margin);
  PipelineInput pin = make_pipeline_input(out.input, out.domain);
  check_inside_domain(out.input.objects, pin.domain);

  const bool voronoi = wants_voronoi(options.scaffold, pin, options.mesh.transitions);
  out.scaffold = voronoi ? "voronoi" : "cuboid";
  nlohmann::json parameters = parameters_json(options);
  parameters["scaffold"] = out.scaffold;
  if (options.stop_after_scaffold) {
    out.scaffold_only = scaffold_only(pin, voronoi);
    parameters["stop_after"] = "scaffold";
    out.report = {{"command", "mesh"},
                  {"objects", objects_json(out.input, source.notes)},
                  {"domain", domain_json(pin.domain)},
                  {"parameters", parameters},
                  {"scaffold", out.scaffold_only->section}};
    return out;
  }

  nlohmann::json scaffold_section;
  if (voronoi) {
    if (progress) progress("voronoi scaffold", 0);
    std::function<void(const std::string&)> lines;
    if (progress) lines = [&](const std::string& line) { progress(line, NAN); };
    try {
      pin.scaffold = voronoi_blocks(pin, scaffold_section,
                                    options.scaffold == ScaffoldChoice::Auto ? kAutoMaxSites : scaffold::ScaffoldOptions{}.max_sites,
                                    lines);
    } catch (const Error& e) {
      // Asked for by name: the error stands. Chosen by auto: the cuboid start, said in the result and the report.
      if (options.scaffold == ScaffoldChoice::Voronoi || e.kind() != ErrorKind::ScaffoldFailed) throw;
      out.scaffold = "cuboid";
      out.scaffold_fallback = e.what();
      parameters["scaffold"] = out.scaffold;
      parameters["scaffold_fallback"] = out.scaffold_fallback;
      scaffold_section = nullptr;
    }
  }

  out.mesh = run_mesh_pipeline(pin, options.mesh, [&](const std::string& stage) {
    if (progress) progress(stage, 0);
  });
  out.report = mesh_report_json(out.input, source.notes, out.mesh, parameters);
  if (!source.level_set.is_null()) out.report["level_set"] = source.level_set;
  if (!scaffold_section.is_null()) out.report["scaffold"] = scaffold_section;
  out.report["resources"] = {{"estimated_boundary_leaves", out.estimate.boundary_leaves},
                             {"estimated_leaves", out.estimate.leaves},
                             {"estimated_hexes", out.estimate.hexes},
                             {"estimated_bytes", out.estimate.bytes},
                             {"estimated_levels", out.estimate.levels},
                             {"max_memory", options.mesh.max_memory},
                             // from the cell tree actually built: what a scaffold run is checked against
                             {"tree_estimated_hexes", out.mesh.tree_estimate.hexes},
                             {"tree_estimated_bytes", out.mesh.tree_estimate.bytes}};
  return out;
}

}  // namespace hexref
