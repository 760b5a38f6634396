#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "input/domain.h"
#include "io/atomic_file.h"
#include "io/hex_mesh_io.h"
#include "report/cross_section.h"
#include "report/json_values.h"

namespace hexref::cli {

namespace {

const std::vector<OptionSpec> kMeshOptions = {
    {"-o", true, "output mesh: .vtu .vtk .msh .inp .mesh .hex"},
    {"--report", true, "write the JSON report here"},
    {"--picture", true, "write a PNG cross-section (plane z = domain centre) here"},
    {"--tolerance", true, "tolerance in model units, rounded to a power of two of the longest side"},
    {"--levels", true, "number of subdivision levels (default 6; alternative to --tolerance)"},
    {"--tolerance-rounding", true, "linear (default) | log | floor"},
    {"--domain", true, "x0,y0,z0,x1,y1,z1 (default: bounding box grown by --margin, made a cube)"},
    {"--margin", true, "domain margin per side, relative to the longest side (default 0.1)"},
    {"--split", true, "adaptive (default) | uniform"},
    {"--smooth", true, "smoothing steps (smoothing is built in issue 4; only 0 is accepted now)"},
    {"--features", false, "feature detection (issue 4; refused now)"},
    {"--no-features", false, "no feature detection"},
    {"--merge-angle", true, "boundary cell merging (issue 4; refused now)"},
    {"--check", true, "cheap (default) | full: which invariants run after meshing"},
    {"--threads", true, "worker threads (default: all cores); output is identical for every count"},
    {"--msh-version", true, "4.1 (default) | 2.2 for .msh output"},
    {"--cut-clamp", true, "cut points stay in [c, 1-c] of their cell edge (default 0.1)"},
    {"--extra-levels", true, "levels a run may add when two surfaces share a cell (default 2)"},
    {"--split-tunnels", false, "S38 literally: while tunnel cells remain, mesh one level deeper (within --extra-levels)"},
    {"--snap-factor", true, "BOUNDARY corners within this many tolerances may be snapped across the surface to avoid a bridge piece (default 1)"},
    {"--keep-invalid", false, "write the mesh even when an invariant fails (exit code stays 1)"},
    {"--quiet", false, "no progress on the terminal"},
    {"--help", false, "this help"},
};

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
  const std::string check = args.value("--check").value_or("cheap");
  if (check == "cheap") o.check = CheckLevel::Cheap;
  else if (check == "full") o.check = CheckLevel::Full;
  else throw Error(ErrorKind::BadOption, "--check must be cheap or full, not '" + check + "'");
  o.final_split.cut_clamp = args.number("--cut-clamp", 0.1);
  if (!(o.final_split.cut_clamp >= 0.01 && o.final_split.cut_clamp <= 0.45))
    throw Error(ErrorKind::BadOption, "--cut-clamp must be in [0.01, 0.45]");
  o.extra_levels = args.integer("--extra-levels", 2);
  if (o.extra_levels < 0 || o.extra_levels > 4) throw Error(ErrorKind::BadOption, "--extra-levels must be in [0, 4]");
  o.split_tunnels = args.has("--split-tunnels");
  o.snap_factor = args.number("--snap-factor", 1.0);
  if (!(o.snap_factor >= 0 && o.snap_factor <= 2)) throw Error(ErrorKind::BadOption, "--snap-factor must be in [0, 2]");
  if (args.integer("--smooth", 0) != 0)
    throw Error(ErrorKind::BadOption, "--smooth: centroid smoothing is not built yet (issue 4); use --smooth 0");
  if (args.has("--features")) throw Error(ErrorKind::BadOption, "--features: feature detection is not built yet (issue 4)");
  if (args.has("--merge-angle")) throw Error(ErrorKind::BadOption, "--merge-angle: cell merging is not built yet (issue 4)");
  parameters = {{"split", split}, {"check", check}, {"scaffold", "cuboid"}, {"smooth", 0}, {"features", false},
                {"cut_clamp", o.final_split.cut_clamp}, {"snap_factor", o.snap_factor},
                {"split_tunnels", o.split_tunnels}, {"extra_levels", o.extra_levels},
                {"tolerance_rounding", args.value("--tolerance-rounding").value_or("linear")}};
  return o;
}

}  // namespace

int cmd_mesh(const std::vector<std::string>& argv) {
  const Args args(argv, kMeshOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref mesh FILE... -o OUT [options]", kMeshOptions).c_str(), stdout);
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
  nlohmann::json parameters;
  const MeshOptions options = mesh_options(args, parameters);
  std::unique_ptr<tbb::global_control> threads;
  if (args.has("--threads")) {
    const int n = args.integer("--threads", 1);
    if (n < 1) throw Error(ErrorKind::BadOption, "--threads must be at least 1");
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
    parameters["threads"] = n;
  }

  std::vector<std::string> notes;
  const LoadedInput input = load_surfaces(args.positional(), notes);
  PipelineInput pin;
  pin.objects = input.objects;
  for (const auto& info : input.info) {
    pin.nesting_depth.push_back(info.orientation.nesting_depth);
    pin.euler.push_back(info.topology.euler);
    pin.volume.push_back(info.topology.signed_volume);
  }
  if (args.has("--domain")) {
    if (args.has("--margin")) throw Error(ErrorKind::BadOption, "give --domain or --margin, not both");
    pin.domain = parse_domain(*args.value("--domain"));
  } else {
    pin.domain = cube_around(domain_from_margin(input.objects, args.number("--margin", 0.1)));
  }
  check_inside_domain(input.objects, pin.domain);

  const bool show = !args.has("--quiet") && ::isatty(2);
  const MeshResult result = run_mesh_pipeline(pin, options, [&](const std::string& stage) {
    if (show) std::fprintf(stderr, "hexref: %s...\n", stage.c_str());
  });
  const nlohmann::json report = mesh_report_json(input, notes, result, parameters);
  if (args.has("--report"))
    write_file_atomically(*args.value("--report"), [&](std::FILE* f) { std::fputs((report.dump(2) + "\n").c_str(), f); });
  const bool ok = result.ok();
  if (ok || args.has("--keep-invalid")) {
    write_hex_mesh(out, result.mesh, write_options);
    if (args.has("--picture")) {
      const double z = 0.5 * (pin.domain.lo.z + pin.domain.hi.z) + 0.37 * result.tolerance.rounded / 2;
      write_cross_section_png(*args.value("--picture"), result.mesh, pin.domain, z, 900);
    }
  }
  if (result.levels_raised)
    std::printf("hexref mesh: levels raised by %d from %d: %s\n", result.levels_raised,
                result.tolerance.levels - result.levels_raised, result.raise_reason.c_str());
  std::printf("hexref mesh: %zu hexes, %zu vertices, %zu hanging nodes, %d levels (tolerance %.6g), min scaled Jacobian "
              "%.4f, %lld inverted\n",
              result.mesh.hexes.size(), result.mesh.vertices.size(), result.mesh.hanging.size(), result.tolerance.levels,
              result.tolerance.rounded, result.min_scaled_jacobian, (long long)result.inverted);
  for (const auto& r : result.invariants) {
    if (r.ok()) continue;
    std::printf("invariant %s FAILED (%lld of %lld): %s\n", r.id.c_str(), (long long)r.violations, (long long)r.checked,
                r.description.c_str());
    for (const auto& e : r.examples) std::printf("  %s\n", e.detail.c_str());
  }
  if (!ok) {
    std::printf("%s\n", args.has("--keep-invalid") ? "mesh written although invariants failed (--keep-invalid)"
                                                   : "no mesh written: invariants failed (see above; --keep-invalid writes it)");
    return 1;
  }
  return 0;
}

}  // namespace hexref::cli
