// `hexref tet2hex`: the TetGen tet-to-hex baseline of S89 (src/tet2hex/tet2hex.h) on the same domain box as
// `hexref mesh` (bounding box + margin, made a cube, or --domain).
#include <cmath>
#include <cstdio>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/error.h"
#include "input/read_surfaces.h"
#include "input/domain.h"
#include "input/validate.h"
#include "io/hex_mesh_io.h"
#include "pipeline/resource_estimate.h"
#include "tet2hex/tet2hex.h"

namespace hexref::cli {

namespace {
const std::vector<OptionSpec> kTet2HexOptions = {
    {"-o", true, "output mesh: .vtu .vtk .msh .inp .mesh .hex .exo .e"},
    {"--quality", true, "TetGen radius-edge bound -q (default 1.414)"},
    {"--max-volume", true, "TetGen volume bound -a in model units^3"},
    {"--tolerance", true, "edge length T: volume bound T^3/(6 sqrt 2), a regular tet of edge T (default: longest side / 32)"},
    {"--switches", true, "TetGen switches used instead of pq<quality>a<volume> (p, z, A, Q are always added)"},
    {"--domain", true, "x0,y0,z0,x1,y1,z1 (default: bounding box grown by --margin, made a cube)"},
    {"--margin", true, "domain margin per side, relative to the longest side (default 0.1)"},
    {"--max-memory", true, "refuse (exit 3) when the estimated peak memory exceeds this, e.g. 4G (default: half the physical memory)"},
    {"--help", false, "this help"},
};
}  // namespace

int cmd_tet2hex(const std::vector<std::string>& argv) {
  const Args args(argv, kTet2HexOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref tet2hex FILE... -o OUT [--quality Q] [--max-volume V | --tolerance T] [--switches S]",
                         kTet2HexOptions)
                   .c_str(),
               stdout);
    return 0;
  }
  if (!args.has("-o")) throw Error(ErrorKind::BadOption, "hexref tet2hex needs -o OUT");
  const std::string out = *args.value("-o");
  require_writable_hex_format(out);  // refused before any work
  if (args.has("--max-volume") && args.has("--tolerance"))
    throw Error(ErrorKind::BadOption, "give --max-volume or --tolerance, not both");
  if (args.has("--domain") && args.has("--margin")) throw Error(ErrorKind::BadOption, "give --domain or --margin, not both");
  TetgenOptions options;
  options.quality = args.number("--quality", 1.414);
  if (!(options.quality >= 1.0 && options.quality <= 10)) throw Error(ErrorKind::BadOption, "--quality must be in [1, 10]");
  options.switches = args.value("--switches").value_or("");
  if (options.switches.find_first_of(" \t\n-") != std::string::npos)
    throw Error(ErrorKind::BadOption, "--switches: give TetGen's letters without '-' or spaces, e.g. pq1.2a0.01");

  std::vector<std::string> notes;
  const LoadedInput input = load_surfaces(args.positional(), notes);
  std::vector<int> nesting;
  for (const auto& info : input.info) nesting.push_back(info.orientation.nesting_depth);
  const Box3 domain = choose_domain(input.objects, domain_option(args), args.number("--margin", 0.1));
  check_inside_domain(input.objects, domain);
  if (args.has("--max-volume")) {
    options.max_volume = args.number("--max-volume", 0);
    if (!(options.max_volume > 0 && std::isfinite(options.max_volume)))
      throw Error(ErrorKind::BadOption, "--max-volume must be positive");
  } else {
    const double t = args.number("--tolerance", domain.longest_side() / 32);
    if (!(t > 0 && std::isfinite(t))) throw Error(ErrorKind::BadOption, "--tolerance must be positive");
    options.max_volume = regular_tet_volume(t);
  }
  const uint64_t max_memory =
      args.has("--max-memory") ? parse_bytes(*args.value("--max-memory"), "--max-memory") : default_memory_limit();
  check_memory_estimate(estimate_tet2hex_resources(domain, options.max_volume), max_memory);
  const TetMesh tets = tetrahedralize_domain(input.objects, nesting, domain, options);
  const HexMesh mesh = tets_to_hexes(tets);
  write_hex_mesh(out, mesh);
  std::printf("hexref tet2hex: TetGen -%s: %zu points, %zu tets -> %zu hexes, %zu vertices\n",
              tetgen_switches(options).c_str(), tets.points.size(), tets.tets.size(), mesh.hexes.size(),
              mesh.vertices.size());
  return 0;
}

}  // namespace hexref::cli
