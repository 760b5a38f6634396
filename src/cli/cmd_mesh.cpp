#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/levelset_cli.h"
#include "cli/option_values.h"
#include "core/cancel.h"
#include "core/error.h"
#include "core/parallel.h"
#include "input/read_surfaces.h"
#include "io/atomic_file.h"
#include "io/hex_mesh_io.h"
#include "pipeline/mesh_run.h"
#include "report/cross_section.h"
#include "scaffold/scaffold_output.h"

namespace hexref::cli {

namespace {

const std::vector<OptionSpec> kMeshOptions = with_level_set_options({
    {"-o", true, "output mesh: .vtu .vtk .msh .inp .mesh .hex"},
    {"--report", true, "write the JSON report here"},
    {"--picture", true, "write a PNG cross-section (plane z = domain centre) here"},
    {"--tolerance", true, "tolerance in model units, rounded to a power of two of the longest side"},
    {"--levels", true, "number of subdivision levels (default 6; alternative to --tolerance)"},
    {"--tolerance-rounding", true, "linear (default) | log | floor"},
    {"--domain", true, "x0,y0,z0,x1,y1,z1 (default: bounding box grown by --margin, made a cube)"},
    {"--margin", true, "domain margin per side, relative to the longest side (default 0.1)"},
    {"--split", true, "adaptive (default) | uniform"},
    {"--transitions", true, "hanging (default) | templates: adaptive leaves next to finer ones keep hanging nodes or are filled with conforming templates (spec/transitions.md)"},
    {"--smooth", true, "centroid smoothing steps with the exact Jacobian gate (default 10; 0: none)"},
    {"--smooth-quality", true, "also undo moves leaving a hex below min(this, its scaled Jacobian before the step) (default 0.3; 0: positivity only, the paper)"},
    {"--optimise", true, "sweeps of local optimisation of the hexes below --optimise-target after smoothing, exact gate (default 4; 0: none)"},
    {"--optimise-target", true, "scaled Jacobian below which hexes are optimised (default 0.5)"},
    {"--distance-fit", true, "passes pulling interface vertices farther than the tolerance towards their surface, exact gate (default 4; 0: none)"},
    {"--crease-fit", true, "rounds pulling interface vertices onto the input's creases where these are far from the interface edges, then optimising, exact gate (default 16; 0: none)"},
    {"--features", false, "feature detection and crease rules (default)"},
    {"--no-feature-capture", false, "keep the per-vertex tags; do not put interface edge chains on the input's creases"},
    {"--no-features", false, "no feature detection: every interface vertex uses the surface rule"},
    {"--feature-angle", true, "degrees: normals further apart make a feature (default acos 0.9 = 25.84)"},
    {"--corner-angle", true, "degrees: a feature is a corner when a normal is within this of the crease axis (default acos 0.7 = 45.57)"},
    {"--merge-interior", false, "S58: keep interior leaves whose face and edge neighbours share their level as one hex (hanging nodes result)"},
    {"--merge-angle", true, "boundary cell merging (S59): merge pairs of boundary hexes whose boundary faces' normals differ by at most DEG (off by default; creates hanging nodes)"},
    {"--check", true, "cheap (default) | full: which invariants run after meshing"},
    {"--threads", true, "worker threads (default: all cores); output is identical for every count"},
    {"--max-memory", true, "refuse (exit 3) when the estimated peak memory exceeds this, e.g. 4G (default: half the physical memory)"},
    {"--time-limit", true, "stop with error time-limit (exit 3), nothing written, after this many seconds"},
    {"--msh-version", true, "4.1 (default) | 2.2 for .msh output"},
    {"--cut-clamp", true, "cut points stay in [c, 1-c] of their cell edge (default 0.25)"},
    {"--extra-levels", true, "levels a run may add when two surfaces share a cell (default 2)"},
    {"--split-tunnels", false, "S38 literally: while tunnel cells remain, mesh one level deeper (within --extra-levels)"},
    {"--no-topology-raise", false, "do not mesh one level deeper (within --extra-levels) when an interface's topology differs from its surface's"},
    {"--no-thin-part-repair", false, "when an interface's topology still differs at the deepest level, do not snap corners into parts thinner than a cell"},
    {"--snap-factor", true, "BOUNDARY corners within this many tolerances may be snapped across the surface to avoid a bridge piece (default 1)"},
    {"--scaffold", true, "auto (default: voronoi for two or more side-by-side objects, else cuboid) | cuboid | voronoi: the start of the subdivision (S10-S22; voronoi: the objects' Voronoi cells split radially into hexes, each subdivided)"},
    {"--stop-after", true, "scaffold: write the scaffold itself (.vtu, cell-data 'cell' and 'object') and its report, no meshing"},
    {"--keep-invalid", false, "write the mesh even when an invariant fails (exit code stays 1)"},
    {"--quiet", false, "no progress on the terminal"},
    {"--help", false, "this help"},
});

// Refuses an output that cannot be written before any work is done: otherwise a failure after meshing
// would leave the outputs written before it (the report, the mesh) next to an exit code of 2. What this
// cannot foresee (a full disk, a folder removed meanwhile) still fails in the atomic writer.
void check_writable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!p.has_filename()) throw Error(ErrorKind::WriteFailed, "cannot write '" + path + "': not a file name", path);
  if (!fs::is_directory(folder, ec))
    throw Error(ErrorKind::WriteFailed, "cannot write '" + path + "': folder '" + folder.string() + "' does not exist", path);
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw Error(ErrorKind::WriteFailed, "cannot write '" + path + "': folder '" + folder.string() + "' is not writable", path);
  if (fs::is_directory(p, ec)) throw Error(ErrorKind::WriteFailed, "cannot write '" + path + "': it is a folder", path);
}

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

MeshOptions mesh_options(const Args& args) {
  MeshOptions o;
  if (args.has("--tolerance") && args.has("--levels"))
    throw Error(ErrorKind::BadOption, "give --tolerance or --levels, not both");
  o.tolerance = args.number("--tolerance", 0);
  if (args.has("--tolerance") && !(o.tolerance > 0)) throw Error(ErrorKind::BadOption, "--tolerance must be positive");
  o.levels = args.integer("--levels", 6);
  o.rounding = parse_rounding(args.value("--tolerance-rounding").value_or("linear"));
  const std::string split = args.value("--split").value_or("adaptive");
  if (split == "adaptive") o.split = SplitMode::Adaptive;
  else if (split == "uniform") o.split = SplitMode::Uniform;
  else throw Error(ErrorKind::BadOption, "--split must be adaptive or uniform, not '" + split + "'");
  const std::string transitions = args.value("--transitions").value_or("hanging");
  if (transitions == "hanging") o.transitions = TransitionMode::Hanging;
  else if (transitions == "templates") o.transitions = TransitionMode::Templates;
  else throw Error(ErrorKind::BadOption, "--transitions must be hanging or templates, not '" + transitions + "'");
  const std::string check = args.value("--check").value_or("cheap");
  if (check == "cheap") o.check = CheckLevel::Cheap;
  else if (check == "full") o.check = CheckLevel::Full;
  else throw Error(ErrorKind::BadOption, "--check must be cheap or full, not '" + check + "'");
  o.final_split.cut_clamp = args.number("--cut-clamp", 0.25);
  o.extra_levels = args.integer("--extra-levels", 2);
  o.split_tunnels = args.has("--split-tunnels");
  o.topology_raise = !args.has("--no-topology-raise");
  o.thin_part_repair = !args.has("--no-thin-part-repair");
  o.final_split.merge_interior = args.has("--merge-interior");
  o.snap_factor = args.number("--snap-factor", 1.0);
  o.smooth.steps = args.integer("--smooth", 10);
  o.smooth.min_quality = args.number("--smooth-quality", 0.3);
  o.optimise.sweeps = args.integer("--optimise", 4);
  o.optimise.target = args.number("--optimise-target", 0.5);
  o.distance_fit.passes = args.integer("--distance-fit", 4);
  o.crease_fit.rounds = args.integer("--crease-fit", 16);
  if (args.has("--features") && args.has("--no-features"))
    throw Error(ErrorKind::BadOption, "give --features or --no-features, not both");
  o.features.enabled = !args.has("--no-features");
  o.features.capture = !args.has("--no-feature-capture");
  auto angle = [&](const char* name, double fallback_cos) {
    if (!args.has(name)) return fallback_cos;
    const double deg = args.number(name, 0);
    if (!(deg > 0 && deg < 90)) throw Error(ErrorKind::BadOption, std::string(name) + " must be in (0, 90) degrees");
    return std::cos(deg * M_PI / 180);
  };
  o.features.cos_sharp = angle("--feature-angle", 0.9);
  o.features.cos_corner = angle("--corner-angle", 0.7);
  if (args.has("--merge-angle")) {  // given, it must be an angle (the library's negative default means off)
    o.boundary_merge.max_angle_degrees = args.number("--merge-angle", 0);
    if (!(o.boundary_merge.max_angle_degrees >= 0)) throw Error(ErrorKind::BadOption, "--merge-angle must be in [0, 90) degrees");
  }
  check_mesh_options(o);
  return o;
}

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

ScaffoldChoice scaffold_choice(const std::string& text) {
  if (text == "auto") return ScaffoldChoice::Auto;
  if (text == "cuboid") return ScaffoldChoice::Cuboid;
  if (text == "voronoi") return ScaffoldChoice::Voronoi;
  throw Error(ErrorKind::BadOption, "--scaffold must be auto, cuboid or voronoi, not '" + text + "'");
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
  const Args args(argv, kMeshOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref mesh FILE... | --volume V --iso X... | --level-set NAME  -o OUT [options]", kMeshOptions).c_str(), stdout);
    return 0;
  }
  if (!args.has("-o")) throw Error(ErrorKind::BadOption, "hexref mesh needs -o OUT");
  const std::string out = *args.value("-o");
  HexWriteOptions write_options;
  const std::string msh = args.value("--msh-version").value_or("4.1");
  if (msh == "4.1") write_options.msh_version = 41;
  else if (msh == "2.2") write_options.msh_version = 22;
  else throw Error(ErrorKind::BadOption, "--msh-version must be 4.1 or 2.2");
  if (hex_mesh_format(out).empty())  // refused before any work
    throw Error(ErrorKind::UnsupportedFormat, "cannot write '" + out + "': use .vtu .vtk .msh .inp .mesh or .hex");
  if (args.has("--picture") && !ends_with_png(*args.value("--picture")))
    throw Error(ErrorKind::UnsupportedFormat, "cannot write '" + *args.value("--picture") + "': the picture is a .png");
  std::vector<std::filesystem::path> outputs;
  for (const char* option : {"-o", "--report", "--picture"}) {
    if (!args.has(option)) continue;
    check_writable(*args.value(option));
    std::error_code ec;
    auto p = std::filesystem::weakly_canonical(*args.value(option), ec);
    if (ec) p = std::filesystem::path(*args.value(option)).lexically_normal();
    for (const auto& q : outputs)
      if (p == q) throw Error(ErrorKind::BadOption, std::string(option) + ": '" + *args.value(option) + "' is already an output of this run");
    outputs.push_back(p);
  }
  MeshRunOptions options;
  options.mesh = mesh_options(args);
  options.mesh.max_memory =
      args.has("--max-memory") ? parse_bytes(*args.value("--max-memory"), "--max-memory") : default_memory_limit();
  if (args.has("--time-limit")) {
    const double seconds = args.number("--time-limit", 0);
    if (!(seconds > 0 && seconds <= 1e7)) throw Error(ErrorKind::BadOption, "--time-limit must be in (0, 1e7] seconds");
    options.time_limit = seconds;
    arm_time_limit(seconds);  // here, so that reading the input counts too
  }
  install_stop_signal_handlers();  // from here on SIGINT/SIGTERM stop the run cleanly (core/cancel.h)
  options.scaffold = scaffold_choice(args.value("--scaffold").value_or("auto"));
  options.stop_after_scaffold = args.has("--stop-after");
  if (options.stop_after_scaffold && *args.value("--stop-after") != "scaffold")
    throw Error(ErrorKind::BadOption, "--stop-after must be scaffold, not '" + *args.value("--stop-after") + "'");
  if (options.stop_after_scaffold && hex_mesh_format(out) != "vtu")
    throw Error(ErrorKind::UnsupportedFormat, "--stop-after scaffold writes .vtu only, not '" + out + "'");
  std::unique_ptr<ThreadLimit> threads;  // for reading too (the contouring of a level set is parallel)
  if (args.has("--threads")) {
    options.threads = args.integer("--threads", 1);
    if (options.threads < 1) throw Error(ErrorKind::BadOption, "--threads must be at least 1");
    threads = std::make_unique<ThreadLimit>(options.threads);
  }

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
  }
  outputs_together.commit();
  if (!result.raise_skipped.empty()) std::printf("hexref mesh: levels not raised: %s\n", result.raise_skipped.c_str());
  if (result.levels_raised)
    std::printf("hexref mesh: levels raised by %d from %d: %s\n", result.levels_raised,
                result.tolerance.levels - result.levels_raised, result.raise_reason.c_str());
  std::printf("hexref mesh: %zu hexes, %zu vertices, %zu hanging nodes, %d levels (tolerance %.6g), min scaled Jacobian "
              "%.4f, %lld inverted\n",
              result.mesh.hexes.size(), result.mesh.vertices.size(), result.mesh.hanging.size(), result.tolerance.levels,
              result.tolerance.rounded, result.min_scaled_jacobian, (long long)result.inverted);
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
