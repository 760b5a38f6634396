#include "cli/mesh_args.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <filesystem>

#include "cli/levelset_cli.h"
#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/error.h"

namespace hexref::cli {

namespace {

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
    {"--transitions", true, "auto (default) | templates | hanging: adaptive leaves next to finer ones are filled with conforming templates (no hanging nodes) or keep hanging nodes; auto: templates on the cuboid, hanging nodes on a Voronoi scaffold's blocks, and --scaffold auto takes the cuboid (spec/transitions.md)"},
    {"--smooth", true, "centroid smoothing steps with the exact Jacobian gate (default 10; 0: none)"},
    {"--smooth-quality", true, "also undo moves leaving a hex below min(this, its scaled Jacobian before the step) (default 0.3; 0: positivity only, the paper)"},
    {"--optimise", true, "sweeps of local optimisation of the hexes below --optimise-target after smoothing, exact gate (default 4; 0: none)"},
    {"--optimise-target", true, "scaled Jacobian below which hexes are optimised (default 0.5)"},
    {"--distance-fit", true, "passes pulling interface vertices farther than the tolerance towards their surface, exact gate (default 4; 0: none)"},
    {"--crease-fit", true, "rounds pulling interface vertices onto the input's creases where these are far from the interface edges, then optimising, exact gate (default 16; 0: none)"},
    {"--lift", true, "rounds lifting the mesh's minimum scaled Jacobian after the crease fit: the vertices of the hexes near the minimum move where the minimum of their hexes is kept and their mean rises, exact gate; where single moves stop, the vertices of tied hexes move together (default 60; 0: none)"},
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
    {"--extra-levels", true, "levels a boundary cell may go deeper when two surfaces share a cell or a topology differs (default 2)"},
    {"--pillow", true, "both | inside | outside: insert a layer of hexes on these sides of every interface before smoothing (issue 21; spec/pillowing.md)"},
    {"--global-raise", false, "go deeper with the whole mesh instead of only the surfaces concerned (the behaviour before local refinement)"},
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
  const std::string transitions = args.value("--transitions").value_or("auto");
  if (transitions == "auto") o.transitions = TransitionMode::Auto;
  else if (transitions == "hanging") o.transitions = TransitionMode::Hanging;
  else if (transitions == "templates") o.transitions = TransitionMode::Templates;
  else throw Error(ErrorKind::BadOption, "--transitions must be auto, templates or hanging, not '" + transitions + "'");
  const std::string check = args.value("--check").value_or("cheap");
  if (check == "cheap") o.check = CheckLevel::Cheap;
  else if (check == "full") o.check = CheckLevel::Full;
  else throw Error(ErrorKind::BadOption, "--check must be cheap or full, not '" + check + "'");
  o.final_split.cut_clamp = args.number("--cut-clamp", 0.25);
  o.extra_levels = args.integer("--extra-levels", 2);
  o.split_tunnels = args.has("--split-tunnels");
  o.topology_raise = !args.has("--no-topology-raise");
  o.local_refinement = !args.has("--global-raise");
  if (const auto side = args.value("--pillow")) {
    if (*side != "both" && *side != "inside" && *side != "outside")
      throw Error(ErrorKind::BadOption, "--pillow must be both, inside or outside");
    o.pillow.enabled = true;
    o.pillow.inside = *side != "outside";
    o.pillow.outside = *side != "inside";
  }
  o.thin_part_repair = !args.has("--no-thin-part-repair");
  o.final_split.merge_interior = args.has("--merge-interior");
  o.snap_factor = args.number("--snap-factor", 1.0);
  o.smooth.steps = args.integer("--smooth", 10);
  o.smooth.min_quality = args.number("--smooth-quality", 0.3);
  o.optimise.sweeps = args.integer("--optimise", 4);
  o.optimise.target = args.number("--optimise-target", 0.5);
  o.distance_fit.passes = args.integer("--distance-fit", 4);
  o.crease_fit.rounds = args.integer("--crease-fit", 16);
  o.lift.rounds = args.integer("--lift", LiftOptions{}.rounds);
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

ScaffoldChoice scaffold_choice(const std::string& text) {
  if (text == "auto") return ScaffoldChoice::Auto;
  if (text == "cuboid") return ScaffoldChoice::Cuboid;
  if (text == "voronoi") return ScaffoldChoice::Voronoi;
  throw Error(ErrorKind::BadOption, "--scaffold must be auto, cuboid or voronoi, not '" + text + "'");
}

}  // namespace

const std::vector<OptionSpec>& mesh_option_specs() { return kMeshOptions; }

HexWriteOptions checked_outputs(const Args& args) {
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
  return write_options;
}

MeshRunOptions mesh_run_options(const Args& args) {
  MeshRunOptions options;
  options.mesh = mesh_options(args);
  options.mesh.max_memory =
      args.has("--max-memory") ? parse_bytes(*args.value("--max-memory"), "--max-memory") : default_memory_limit();
  if (args.has("--time-limit")) {
    const double seconds = args.number("--time-limit", 0);
    if (!(seconds > 0 && seconds <= 1e7)) throw Error(ErrorKind::BadOption, "--time-limit must be in (0, 1e7] seconds");
    options.time_limit = seconds;
  }
  options.scaffold = scaffold_choice(args.value("--scaffold").value_or("auto"));
  options.stop_after_scaffold = args.has("--stop-after");
  if (options.stop_after_scaffold && *args.value("--stop-after") != "scaffold")
    throw Error(ErrorKind::BadOption, "--stop-after must be scaffold, not '" + *args.value("--stop-after") + "'");
  if (options.stop_after_scaffold && hex_mesh_format(*args.value("-o")) != "vtu")
    throw Error(ErrorKind::UnsupportedFormat, "--stop-after scaffold writes .vtu only, not '" + *args.value("-o") + "'");
  if (args.has("--threads")) {
    options.threads = args.integer("--threads", 1);
    if (options.threads < 1) throw Error(ErrorKind::BadOption, "--threads must be at least 1");
  }
  return options;
}

}  // namespace hexref::cli
