#include "cli/levelset_cli.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "io/surface_writers.h"
#include "levelset/analytic.h"
#include "levelset/level_set_input.h"
#include "levelset/volume_readers.h"

namespace hexref::cli {

std::vector<OptionSpec> with_level_set_options(std::vector<OptionSpec> specs) {
  const std::vector<OptionSpec> mine = {
      {"--volume", true, "scalar volume (.mhd .mha .nrrd .nhdr .vtk .vti) instead of surface files"},
      {"--level-set", true, "analytic level set instead of files: " + level_set_names()},
      {"--resolution", true, "--level-set: samples along the longest side (default 48)"},
      {"--iso", true, "isovalue (repeat for nested surfaces); inside is value >= iso (default 0 / the level set's)", true},
      {"--downsample", true, "--volume: average blocks of K (or kx,ky,kz) samples first"},
      {"--smooth-volume", true, "--volume: N passes of the binomial filter [1 2 1]/4 per axis before contouring (default 0)"},
      {"--pad-value", true, "value of the samples outside the volume (default: the smallest sample); below every iso"},
      {"--pad-layers", true, "padding ramp from the border samples to the pad value, in samples (default 1)"},
      {"--contour", true, "mc33 | tetrahedra (default: mc33 for one isovalue, tetrahedra for several: they cannot cross)"},
      {"--keep-largest", false, "per isovalue, keep only the component with the most triangles"},
      {"--min-component-triangles", true, "drop components with fewer triangles"},
      {"--min-component-volume", true, "drop components enclosing less volume (model units^3)"},
      {"--expect-genus", true, "known topology: summed genus per isovalue (once, or once per --iso)", true},
      {"--expect-components", true, "known topology: components per isovalue (once, or once per --iso)", true},
  };
  specs.insert(specs.end() - 1, mine.begin(), mine.end());  // before --help
  return specs;
}

bool level_set_requested(const Args& args) { return args.has("--volume") || args.has("--level-set"); }

namespace {

double parse_number(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(d))
    throw Error(ErrorKind::BadOption, option + " needs a finite number, not '" + text + "'");
  return d;
}

std::vector<int64_t> integers(const Args& args, const std::string& option) {
  std::vector<int64_t> out;
  for (const std::string& v : args.values(option)) {
    const double d = parse_number(v, option);
    if (d != std::floor(d) || d < 0) throw Error(ErrorKind::BadOption, option + " needs a non-negative integer, not '" + v + "'");
    out.push_back(static_cast<int64_t>(d));
  }
  return out;
}

std::array<int, 3> downsample_factors(const std::string& text) {
  std::array<int, 3> f{1, 1, 1};
  std::vector<int> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const double d = parse_number(text.substr(start, comma - start), "--downsample");
    if (d != std::floor(d) || d < 1 || d > 16) throw Error(ErrorKind::BadOption, "--downsample factors are integers in [1, 16]");
    parts.push_back(static_cast<int>(d));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() == 1) f = {parts[0], parts[0], parts[0]};
  else if (parts.size() == 3) f = {parts[0], parts[1], parts[2]};
  else throw Error(ErrorKind::BadOption, "--downsample needs K or kx,ky,kz");
  return f;
}

}  // namespace

LevelSetLoad load_level_set(const Args& args) {
  if (args.has("--volume") && args.has("--level-set")) throw Error(ErrorKind::BadOption, "give --volume or --level-set, not both");
  if (!args.positional().empty())
    throw Error(ErrorKind::BadOption, "surface files and --volume / --level-set do not mix ('" + args.positional()[0] + "')");
  if (args.has("--resolution") && !args.has("--level-set")) throw Error(ErrorKind::BadOption, "--resolution is for --level-set");
  LevelSetOptions options;
  for (const std::string& v : args.values("--iso")) options.isos.push_back(parse_number(v, "--iso"));
  ScalarVolume volume;
  LevelSetLoad out;
  if (args.has("--level-set")) {
    if (args.has("--downsample") || args.has("--smooth-volume"))
      throw Error(ErrorKind::BadOption, "--downsample and --smooth-volume are for --volume");
    const AnalyticLevelSet ls = make_level_set(*args.value("--level-set"));
    volume = sample_level_set(ls, args.integer("--resolution", 48));
    if (options.isos.empty()) options.isos.push_back(ls.iso);
    out.notes.push_back(ls.name + ": analytic, " + std::to_string(volume.dims[0]) + "x" + std::to_string(volume.dims[1]) +
                        "x" + std::to_string(volume.dims[2]) + " samples");
  } else {
    if (options.isos.empty()) throw Error(ErrorKind::BadOption, "--volume needs at least one --iso");
    volume = read_volume(*args.value("--volume"));
    out.notes.push_back(volume.source + ": " + volume.format + ", " + std::to_string(volume.dims[0]) + "x" +
                        std::to_string(volume.dims[1]) + "x" + std::to_string(volume.dims[2]) + " samples");
    if (args.has("--downsample")) volume = downsample(volume, downsample_factors(*args.value("--downsample")));
    if (args.has("--smooth-volume")) volume = binomial_smooth(volume, args.integer("--smooth-volume", 0));
  }
  if (args.has("--pad-value")) options.pad_value = parse_number(*args.value("--pad-value"), "--pad-value");
  options.pad_layers = args.integer("--pad-layers", 1);
  if (args.has("--contour")) {
    const std::string m = *args.value("--contour");
    if (m == "mc33") options.method = ContourMethod::Mc33;
    else if (m == "tetrahedra") options.method = ContourMethod::Tetrahedra;
    else throw Error(ErrorKind::BadOption, "--contour must be mc33 or tetrahedra, not '" + m + "'");
  }
  options.keep_largest = args.has("--keep-largest");
  if (args.has("--min-component-triangles")) options.min_component_triangles = integers(args, "--min-component-triangles").back();
  if (args.has("--min-component-volume")) {
    options.min_component_volume = parse_number(*args.value("--min-component-volume"), "--min-component-volume");
    if (options.min_component_volume < 0) throw Error(ErrorKind::BadOption, "--min-component-volume must not be negative");
  }
  options.expect_genus = integers(args, "--expect-genus");
  options.expect_components = integers(args, "--expect-components");
  std::vector<IsoSurface> surfaces = extract_level_sets(volume, options);
  check_expected_topology(surfaces, options);
  double lowest = options.isos[0];
  for (double iso : options.isos) lowest = std::min(lowest, iso);
  const double pad = options.pad_value ? *options.pad_value : default_pad_value(volume, lowest);
  out.report = level_set_json(volume, options, surfaces, pad);
  for (const IsoSurface& s : surfaces)
    out.notes.push_back(s.label + ": " + std::to_string(s.extracted.triangles) + " triangles in " +
                        std::to_string(s.extracted.components) + " components extracted, " +
                        std::to_string(s.kept.triangles) + " in " + std::to_string(s.kept.components) +
                        " kept (genus " + std::to_string(s.kept.genus) + ")");
  out.input = prepare_level_sets(surfaces);
  return out;
}

}  // namespace hexref::cli

namespace hexref::cli {

void check_write_surface_usage(const Args& args) {
  const std::vector<std::string> files = args.values("--write-surface");
  if (files.empty()) return;
  if (!level_set_requested(args)) throw Error(ErrorKind::BadOption, "--write-surface is for --volume / --level-set");
  const size_t isos = std::max<size_t>(1, args.values("--iso").size());
  if (files.size() != isos)
    throw Error(ErrorKind::BadOption, "--write-surface: give one file per isovalue (" + std::to_string(isos) +
                                          "), not " + std::to_string(files.size()));
  for (const std::string& f : files) {
    std::string ext = std::filesystem::path(f).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
      throw Error(ErrorKind::BadOption, "--write-surface " + f + ": expected .off, .obj, .ply or .stl", f);
  }
}

void write_level_set_surfaces(const std::vector<std::string>& files, const LoadedInput& input) {
  // Objects come in file (isovalue) order, then component order: one group per isovalue label.
  std::vector<SurfaceMesh> merged;
  std::string label;
  for (const SurfaceObject& o : input.objects) {
    if (merged.empty() || o.file != label) merged.emplace_back(), label = o.file;
    SurfaceMesh& m = merged.back();
    const auto base = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), o.mesh.vertices.begin(), o.mesh.vertices.end());
    for (const Tri& t : o.mesh.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  if (merged.size() != files.size())
    throw Error(ErrorKind::BadOption, "--write-surface: " + std::to_string(merged.size()) + " surfaces for " +
                                          std::to_string(files.size()) + " files");
  for (size_t i = 0; i < files.size(); ++i) write_surface(files[i], merged[i]);
}

}  // namespace hexref::cli
