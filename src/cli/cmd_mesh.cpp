#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/levelset_cli.h"
#include "cli/mesh_args.h"
#include "cli/option_values.h"
#include "core/cancel.h"
#include "core/error.h"
#include "core/parallel.h"
#include "input/read_surfaces.h"
#include "io/atomic_file.h"
#include "io/hex_mesh_io.h"
#include "pipeline/mesh_run.h"
#include "quality/jacobian.h"
#include "report/cross_section.h"
#include "report/quality_histogram.h"
#include "scaffold/scaffold_output.h"

namespace hexref::cli {

namespace {

// Where parts thinner than a cell were found when an interface's topology still differed at the deepest level.
void print_thin_parts(const ThinPartsResult& t) {
  if (!t.diagnosed) return;
  std::string repair = t.attempts.empty() ? "no thin-part repair" : "";
  for (const ThinRepairAttempt& a : t.attempts)
    repair += std::string(repair.empty() ? "" : "; ") + "at " + std::to_string(a.levels) + " levels snapping " +
              std::to_string(a.snapped) + " corners into " + (a.walls ? "walls" : "gaps") +
              (a.kept ? " restored the topology (kept)" : " did not restore the topology");
  std::printf("hexref mesh: %lld leaf edges (cell %.6g) cross a part thinner than a cell (%lld of them a wall); %s\n",
              (long long)t.edges, t.leaf_edge, (long long)t.wall_edges, repair.c_str());
  for (const ThinSpot& s : t.spots)
    std::printf("  object %d: %s %.4g wide at (%.6g, %.6g, %.6g), %lld edges there\n", s.object + 1,
                s.wall ? "wall" : "gap", s.width, s.at.x, s.at.y, s.at.z, (long long)s.edges);
}

void write_report(const std::string& path, const nlohmann::json& report) {
  write_file_atomically(path, [&](std::FILE* f) { std::fputs((report.dump(2) + "\n").c_str(), f); });
}

void print_failed_invariants(const std::vector<InvariantReport>& invariants) {
  for (const auto& r : invariants) {
    if (r.ok()) continue;
    std::printf("invariant %s FAILED (%lld of %lld): %s\n", r.id.c_str(), (long long)r.violations, (long long)r.checked,
                r.description.c_str());
    for (const auto& e : r.examples) std::printf("  %s\n", e.detail.c_str());
  }
}

// --stop-after scaffold: the scaffold (.vtu, cell-data `cell` and `object`) and its report instead of a mesh.
int write_scaffold_only(const Args& args, const MeshRunResult& run) {
  const ScaffoldOnly& s = *run.scaffold_only;
  CommitGroup outputs_together;  // every output appears at the end, or none (io/atomic_file.h)
  if (args.has("--report")) write_report(*args.value("--report"), run.report);
  if (s.ok || args.has("--keep-invalid")) scaffold::write_scaffold_vtu(*args.value("-o"), s.blocks, s.cell, s.object);
  outputs_together.commit();
  std::printf("hexref mesh: %s scaffold: %zu sites, %zu cells, %zu hexes, %zu points\n", run.scaffold.c_str(), s.sites,
              s.cells, s.hexes, s.points);
  print_failed_invariants(s.invariants);
  if (!s.ok) {
    std::printf("%s\n", args.has("--keep-invalid") ? "scaffold written although invariants failed (--keep-invalid)"
                                                     : "no scaffold written: invariants failed (see above; --keep-invalid writes it)");
    return 1;
  }
  return 0;
}

}  // namespace

int cmd_mesh(const std::vector<std::string>& argv) {
  const Args args(argv, mesh_option_specs());
  if (args.has("--help")) {
    std::fputs(help_text("hexref mesh FILE... | --volume V --iso X... | --level-set NAME  -o OUT [options]", mesh_option_specs()).c_str(), stdout);
    return 0;
  }
  const HexWriteOptions write_options = checked_outputs(args);  // -o is there from here on
  const std::string out = *args.value("-o");
  MeshRunOptions options = mesh_run_options(args);
  if (options.time_limit > 0) arm_time_limit(options.time_limit);  // here, so that reading the input counts too
  install_stop_signal_handlers();  // from here on SIGINT/SIGTERM stop the run cleanly (core/cancel.h)
  std::unique_ptr<ThreadLimit> threads;  // for reading too (the contouring of a level set is parallel)
  if (options.threads > 0) threads = std::make_unique<ThreadLimit>(options.threads);

  MeshSource source;
  if (level_set_requested(args)) {  // spec/levelset.md: --volume / --level-set instead of surface files
    LevelSetLoad level_set = load_level_set(args);
    source.objects = std::move(level_set.input);
    source.notes = std::move(level_set.notes);
    source.level_set = std::move(level_set.report);
  }
  if (args.has("--domain") && args.has("--margin"))
    throw Error(ErrorKind::BadOption, "give --domain or --margin, not both");
  if (!level_set_requested(args)) source.surfaces = read_surfaces(args.positional(), source.notes);
  options.domain = domain_option(args);
  options.margin = args.number("--margin", 0.1);

  const bool show = !args.has("--quiet") && ::isatty(2);
  const MeshRunResult run = run_mesh(std::move(source), options, [&](const std::string& stage, double fraction) {
    if (!show) return;
    if (std::isnan(fraction)) std::fprintf(stderr, "hexref: %s\n", stage.c_str());
    else if (fraction == 0) std::fprintf(stderr, "hexref: %s...\n", stage.c_str());
  });
  if (run.scaffold_only) return write_scaffold_only(args, run);
  if (!run.scaffold_fallback.empty())
    std::printf("hexref mesh: the Voronoi scaffold failed (%s); meshed on the cuboid scaffold\n", run.scaffold_fallback.c_str());
  const MeshResult& result = run.mesh;
  CommitGroup outputs_together;  // every output appears at the end, or none (io/atomic_file.h)
  if (args.has("--report")) write_report(*args.value("--report"), run.report);
  const bool ok = result.ok();
  if (ok || args.has("--keep-invalid")) {
    write_hex_mesh(out, result.mesh, write_options);
    if (args.has("--picture")) {
      const double z = 0.5 * (run.domain.lo.z + run.domain.hi.z) + 0.37 * result.tolerance.rounded / 2;
      write_cross_section_png(*args.value("--picture"), result.mesh, run.domain, z, 900);
    }
    if (args.has("--histogram"))
      write_quality_histogram_png(*args.value("--histogram"), bin_scaled_jacobians(scaled_jacobians(result.mesh)));
  }
  outputs_together.commit();
  if (!result.raise_skipped.empty()) std::printf("hexref mesh: levels not raised: %s\n", result.raise_skipped.c_str());
  if (result.levels_raised)
    std::printf("hexref mesh: levels raised by %d from %d%s: %s\n", result.levels_raised, result.requested_levels,
                result.refinement.local() ? " where needed" : "", result.raise_reason.c_str());
  const std::string finest =
      result.finest_levels > result.tolerance.levels ? ", " + std::to_string(result.finest_levels) + " where refined" : "";
  std::printf("hexref mesh: %zu hexes, %zu vertices, %zu hanging nodes, %d levels%s (tolerance %.6g), min scaled "
              "Jacobian %.4f, %lld inverted\n",
              result.mesh.hexes.size(), result.mesh.vertices.size(), result.mesh.hanging.size(), result.tolerance.levels,
              finest.c_str(), result.tolerance.rounded, result.min_scaled_jacobian, (long long)result.inverted);
  if (const WorstHex& w = result.worst_hex; w.hex >= 0)
    std::printf("hexref mesh: worst hex %lld (scaled Jacobian %.4f, region %d, level %d) at (%.6g, %.6g, %.6g); its corners: %s\n",
                (long long)w.hex, w.scaled_jacobian, w.region, w.level, w.centre.x, w.centre.y, w.centre.z,
                w.summary().c_str());
  if ((ok || args.has("--keep-invalid")) && !result.mesh.hanging.empty() && !hex_format_carries_hanging(hex_mesh_format(out)))
    std::printf("hexref mesh: %s cannot carry the constraints of its %zu hanging nodes; they are in %s, which solvers do not "
                "read (.inp writes them as *EQUATION; --split uniform and --transitions templates have none)\n",
                out.c_str(), result.mesh.hanging.size(), hanging_sidecar_path(out).c_str());
  print_failed_invariants(result.invariants);
  print_thin_parts(result.thin_parts);
  if (!ok) {
    std::printf("%s\n", args.has("--keep-invalid") ? "mesh written although invariants failed (--keep-invalid)"
                                                   : "no mesh written: invariants failed (see above; --keep-invalid writes it)");
    return 1;
  }
  return 0;
}

}  // namespace hexref::cli
