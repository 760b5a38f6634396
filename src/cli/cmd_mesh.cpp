#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/levelset_cli.h"
#include "cli/mesh_scaffold.h"
#include "core/error.h"
#include "scaffold/build_scaffold.h"
#include "input/domain.h"
#include "core/cancel.h"
#include "core/parallel.h"
#include "io/atomic_file.h"
#include "io/hex_mesh_io.h"
#include "report/cross_section.h"
#include "quality/jacobian.h"
#include "report/quality_histogram.h"
#include "pipeline/resource_estimate.h"
#include "report/json_values.h"

namespace hexref::cli {

namespace {

constexpr int kAutoMaxSites = 48;  // --scaffold auto's bound on the Voronoi site loop (S19)

const std::vector<OptionSpec> kMeshOptions = with_level_set_options({
    {"-o", true, "output mesh: .vtu .vtk .msh .inp .mesh .hex .exo .e"},
    {"--report", true, "write the JSON report here"},
    {"--picture", true, "write a PNG cross-section (plane z = domain centre) here"},
    {"--histogram", true, "write a PNG histogram of the hexes' scaled Jacobian here"},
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

// The domain the run will use, from the surfaces as read (before validation, which can take long on a big
// input): the resource guard answers within a second. Same rule as below (margin, cube), on all vertices.
Box3 estimated_domain(const Args& args, const std::vector<std::pair<std::string, SurfaceMesh>>& read) {
  if (args.has("--domain")) return parse_domain(*args.value("--domain"));
  Box3 b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (const auto& [file, s] : read)
    for (const Vec3& v : s.vertices)
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = std::fmin(b.lo[a], v[a]);
        b.hi[a] = std::fmax(b.hi[a], v[a]);
      }
  if (!(b.lo.x <= b.hi.x)) return {{0, 0, 0}, {1, 1, 1}};
  const double grow = args.number("--margin", 0.1) * b.longest_side();
  for (int a = 0; a < 3; ++a) {
    b.lo[a] -= grow;
    b.hi[a] += grow;
  }
  return cube_around(b);
}

// The resource guard (pipeline/resource_estimate.h), before validation and before any level-dependent allocation.
ResourceEstimate guard_resources(const Args& args, const MeshOptions& o,
                                 const std::vector<std::pair<std::string, SurfaceMesh>>& read, uint64_t limit) {
  const Box3 domain = estimated_domain(args, read);
  const int levels = o.tolerance > 0 ? round_tolerance(o.tolerance, domain.longest_side(), o.rounding, Lattice::kMaxLevels).levels
                                     : o.levels;
  std::vector<const SurfaceMesh*> surfaces;
  for (const auto& r : read) surfaces.push_back(&r.second);
  const ResourceEstimate e = estimate_resources(surfaces, domain, levels, o.split);
  check_memory_estimate(e, limit);
  return e;
}

MeshOptions mesh_options(const Args& args, nlohmann::json& parameters) {
  MeshOptions o;
  if (args.has("--tolerance") && args.has("--levels"))
    throw Error(ErrorKind::BadOption, "give --tolerance or --levels, not both");
  o.tolerance = args.number("--tolerance", 0);
  if (args.has("--tolerance") && !(o.tolerance > 0)) throw Error(ErrorKind::BadOption, "--tolerance must be positive");
  o.levels = args.integer("--levels", 6);
  if (o.levels < 1 || o.levels > Lattice::kMaxLevels)
    throw Error(ErrorKind::BadOption, "--levels must be between 1 and " + std::to_string(Lattice::kMaxLevels));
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
  if (!(o.final_split.cut_clamp >= 0.01 && o.final_split.cut_clamp <= 0.45))
    throw Error(ErrorKind::BadOption, "--cut-clamp must be in [0.01, 0.45]");
  o.extra_levels = args.integer("--extra-levels", 2);
  if (o.extra_levels < 0 || o.extra_levels > 4) throw Error(ErrorKind::BadOption, "--extra-levels must be in [0, 4]");
  o.split_tunnels = args.has("--split-tunnels");
  o.topology_raise = !args.has("--no-topology-raise");
  o.thin_part_repair = !args.has("--no-thin-part-repair");
  o.final_split.merge_interior = args.has("--merge-interior");
  o.snap_factor = args.number("--snap-factor", 1.0);
  if (!(o.snap_factor >= 0 && o.snap_factor <= 2)) throw Error(ErrorKind::BadOption, "--snap-factor must be in [0, 2]");
  o.smooth.steps = args.integer("--smooth", 10);
  if (o.smooth.steps < 0 || o.smooth.steps > 1000) throw Error(ErrorKind::BadOption, "--smooth must be in [0, 1000]");
  o.smooth.min_quality = args.number("--smooth-quality", 0.3);
  if (!(o.smooth.min_quality >= 0 && o.smooth.min_quality < 1))
    throw Error(ErrorKind::BadOption, "--smooth-quality must be in [0, 1)");
  o.optimise.sweeps = args.integer("--optimise", 4);
  if (o.optimise.sweeps < 0 || o.optimise.sweeps > 100) throw Error(ErrorKind::BadOption, "--optimise must be in [0, 100]");
  o.optimise.target = args.number("--optimise-target", 0.5);
  if (!(o.optimise.target > 0 && o.optimise.target <= 1))
    throw Error(ErrorKind::BadOption, "--optimise-target must be in (0, 1]");
  o.distance_fit.passes = args.integer("--distance-fit", 4);
  if (o.distance_fit.passes < 0 || o.distance_fit.passes > 100)
    throw Error(ErrorKind::BadOption, "--distance-fit must be in [0, 100]");
  o.crease_fit.rounds = args.integer("--crease-fit", 16);
  if (o.crease_fit.rounds < 0 || o.crease_fit.rounds > 100)
    throw Error(ErrorKind::BadOption, "--crease-fit must be in [0, 100]");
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
  if (args.has("--merge-angle")) {
    o.boundary_merge.max_angle_degrees = args.number("--merge-angle", 0);
    if (!(o.boundary_merge.max_angle_degrees >= 0 && o.boundary_merge.max_angle_degrees < 90))
      throw Error(ErrorKind::BadOption, "--merge-angle must be in [0, 90) degrees");
  }
  parameters = {{"split", split}, {"transitions", transitions}, {"check", check}, {"scaffold", "cuboid"}, {"smooth", o.smooth.steps},
                {"smooth_quality", o.smooth.min_quality},
                {"optimise", o.optimise.sweeps}, {"optimise_target", o.optimise.target}, {"distance_fit", o.distance_fit.passes}, {"crease_fit", o.crease_fit.rounds}, {"features", o.features.enabled}, {"feature_capture", o.features.capture},
                {"feature_cos", o.features.cos_sharp}, {"corner_cos", o.features.cos_corner},
                {"cut_clamp", o.final_split.cut_clamp}, {"snap_factor", o.snap_factor},
                {"split_tunnels", o.split_tunnels}, {"merge_interior", o.final_split.merge_interior}, {"merge_angle", o.boundary_merge.max_angle_degrees}, {"extra_levels", o.extra_levels}, {"topology_raise", o.topology_raise}, {"thin_part_repair", o.thin_part_repair},
                {"tolerance_rounding", args.value("--tolerance-rounding").value_or("linear")}};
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
  require_writable_hex_format(out);  // refused before any work
  for (const char* option : {"--picture", "--histogram"})
    if (args.has(option) && !ends_with_png(*args.value(option)))
      throw Error(ErrorKind::UnsupportedFormat, "cannot write '" + *args.value(option) + "': the picture is a .png");
  std::vector<std::filesystem::path> outputs;
  for (const char* option : {"-o", "--report", "--picture", "--histogram"}) {
    if (!args.has(option)) continue;
    check_writable(*args.value(option));
    std::error_code ec;
    auto p = std::filesystem::weakly_canonical(*args.value(option), ec);
    if (ec) p = std::filesystem::path(*args.value(option)).lexically_normal();
    for (const auto& q : outputs)
      if (p == q) throw Error(ErrorKind::BadOption, std::string(option) + ": '" + *args.value(option) + "' is already an output of this run");
    outputs.push_back(p);
  }
  nlohmann::json parameters;
  MeshOptions options = mesh_options(args, parameters);
  const uint64_t max_memory =
      args.has("--max-memory") ? parse_bytes(*args.value("--max-memory"), "--max-memory") : default_memory_limit();
  options.max_memory = max_memory;
  parameters["max_memory"] = max_memory;
  if (args.has("--time-limit")) {
    const double seconds = args.number("--time-limit", 0);
    if (!(seconds > 0 && seconds <= 1e7)) throw Error(ErrorKind::BadOption, "--time-limit must be in (0, 1e7] seconds");
    parameters["time_limit"] = seconds;
    arm_time_limit(seconds);
  }
  install_stop_signal_handlers();  // from here on SIGINT/SIGTERM stop the run cleanly (core/cancel.h)
  const std::string scaffold_option = args.value("--scaffold").value_or("auto");
  if (scaffold_option != "cuboid" && scaffold_option != "voronoi" && scaffold_option != "auto")
    throw Error(ErrorKind::BadOption, "--scaffold must be auto, cuboid or voronoi, not '" + scaffold_option + "'");
  std::string scaffold = scaffold_option == "auto" ? "cuboid" : scaffold_option;  // auto: decided on the input below
  const bool stop_after_scaffold = args.has("--stop-after");
  if (stop_after_scaffold && *args.value("--stop-after") != "scaffold")
    throw Error(ErrorKind::BadOption, "--stop-after must be scaffold, not '" + *args.value("--stop-after") + "'");
  if (stop_after_scaffold && hex_mesh_format(out) != "vtu")
    throw Error(ErrorKind::UnsupportedFormat, "--stop-after scaffold writes .vtu only, not '" + out + "'");
  std::unique_ptr<ThreadLimit> threads;
  if (args.has("--threads")) {
    const int n = args.integer("--threads", 1);
    if (n < 1) throw Error(ErrorKind::BadOption, "--threads must be at least 1");
    threads = std::make_unique<ThreadLimit>(n);
    parameters["threads"] = n;
  }

  std::vector<std::string> notes;
  LevelSetLoad level_set;  // spec/levelset.md: --volume / --level-set instead of surface files
  ResourceEstimate estimate;
  if (level_set_requested(args)) {
    level_set = load_level_set(args);
    std::vector<std::pair<std::string, SurfaceMesh>> surfaces;
    for (const SurfaceObject& o : level_set.input.objects) surfaces.push_back({o.file, o.mesh});
    estimate = guard_resources(args, options, surfaces, max_memory);
  }
  notes.insert(notes.end(), level_set.notes.begin(), level_set.notes.end());
  if (args.has("--domain") && args.has("--margin"))
    throw Error(ErrorKind::BadOption, "give --domain or --margin, not both");
  if (!level_set_requested(args)) {
    auto read = read_surfaces(args.positional(), notes);
    estimate = guard_resources(args, options, read, max_memory);
    level_set.input = prepare_objects(std::move(read));
  }
  const LoadedInput& input = level_set.input;
  PipelineInput pin = make_pipeline_input(
      input, args.has("--domain") ? parse_domain(*args.value("--domain"))
                                  : cube_around(domain_from_margin(input.objects, args.number("--margin", 0.1))));
  check_inside_domain(input.objects, pin.domain);
  // auto: the Voronoi scaffold when the box holds two or more side-by-side objects (the paper's case for it).
  const bool nested = std::any_of(pin.nesting_depth.begin(), pin.nesting_depth.end(), [](int d) { return d > 0; });
  if (scaffold_option == "auto" && pin.objects.size() >= 2 && !nested) scaffold = "voronoi";
  parameters["scaffold"] = scaffold;
  if (stop_after_scaffold) return mesh_stop_after_scaffold(args, input, notes, pin, scaffold == "voronoi", parameters);
  nlohmann::json scaffold_section;
  if (scaffold == "voronoi") {
    const bool show_scaffold = !args.has("--quiet") && ::isatty(2);
    if (show_scaffold) std::fprintf(stderr, "hexref: voronoi scaffold...\n");
    std::function<void(const std::string&)> scaffold_progress;
    if (show_scaffold) scaffold_progress = [](const std::string& line) { std::fprintf(stderr, "hexref: %s\n", line.c_str()); };
    try {
      // auto bounds the site loop lower: the cuboid is waiting, and a scaffold of many sites makes a mesh far larger
      // than the cuboid's at the same levels (the shared real models need 42-217 sites; spec/scaffold.md).
      pin.scaffold = voronoi_blocks(pin, scaffold_section,
                                    scaffold_option == "auto" ? kAutoMaxSites : scaffold::ScaffoldOptions{}.max_sites,
                                    scaffold_progress);
    } catch (const Error& e) {
      // Asked for by name: the error stands. Chosen by auto: the cuboid start, said on the terminal and in the report.
      if (scaffold_option == "voronoi" || e.kind() != ErrorKind::ScaffoldFailed) throw;
      parameters["scaffold"] = "cuboid";
      parameters["scaffold_fallback"] = e.what();
      scaffold_section = nullptr;
      std::printf("hexref mesh: the Voronoi scaffold failed (%s); meshed on the cuboid scaffold\n", e.what());
    }
  }

  const bool show = !args.has("--quiet") && ::isatty(2);
  const MeshResult result = run_mesh_pipeline(pin, options, [&](const std::string& stage) {
    if (show) std::fprintf(stderr, "hexref: %s...\n", stage.c_str());
  });
  nlohmann::json report = mesh_report_json(input, notes, result, parameters);
  if (!level_set.report.is_null()) report["level_set"] = level_set.report;
  if (!scaffold_section.is_null()) report["scaffold"] = scaffold_section;
  report["resources"] = {{"estimated_boundary_leaves", estimate.boundary_leaves}, {"estimated_leaves", estimate.leaves}, {"estimated_hexes", estimate.hexes},
                         {"estimated_bytes", estimate.bytes}, {"estimated_levels", estimate.levels},
                         {"max_memory", max_memory},
                         // from the cell tree actually built: what a scaffold run is checked against
                         {"tree_estimated_hexes", result.tree_estimate.hexes},
                         {"tree_estimated_bytes", result.tree_estimate.bytes}};
  CommitGroup outputs_together;  // every output appears at the end, or none (io/atomic_file.h)
  if (args.has("--report"))
    write_file_atomically(*args.value("--report"), [&](std::FILE* f) { std::fputs((report.dump(2) + "\n").c_str(), f); });
  const bool ok = result.ok();
  if (ok || args.has("--keep-invalid")) {
    write_hex_mesh(out, result.mesh, write_options);
    if (args.has("--picture")) {
      const double z = 0.5 * (pin.domain.lo.z + pin.domain.hi.z) + 0.37 * result.tolerance.rounded / 2;
      write_cross_section_png(*args.value("--picture"), result.mesh, pin.domain, z, 900);
    }
    if (args.has("--histogram"))
      write_quality_histogram_png(*args.value("--histogram"), bin_scaled_jacobians(scaled_jacobians(result.mesh)));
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
  for (const auto& r : result.invariants) {
    if (r.ok()) continue;
    std::printf("invariant %s FAILED (%lld of %lld): %s\n", r.id.c_str(), (long long)r.violations, (long long)r.checked,
                r.description.c_str());
    for (const auto& e : r.examples) std::printf("  %s\n", e.detail.c_str());
  }
  print_thin_parts(result.thin_parts);
  if (!ok) {
    std::printf("%s\n", args.has("--keep-invalid") ? "mesh written although invariants failed (--keep-invalid)"
                                                   : "no mesh written: invariants failed (see above; --keep-invalid writes it)");
    return 1;
  }
  return 0;
}

}  // namespace hexref::cli
