#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "report/quality_histogram.h"
#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/error.h"
#include "input/read_surfaces.h"
#include "input/domain.h"
#include "invariants/check_mesh.h"
#include "io/hex_mesh_io.h"
#include "report/oracle_json.h"

namespace hexref::cli {

namespace {
const std::vector<OptionSpec> kCheckOptions = {
    {"--surface", true, "an input surface the mesh must conform to (repeat for several files)", true},
    {"--tolerance", true, "distance tolerance in model units (default: the longest interface edge)"},
    {"--surface-tolerance", true, "bound on the distance from the surfaces to the interfaces (default: twice --tolerance)"},
    {"--domain", true, "x0,y0,z0,x1,y1,z1: the domain box the mesh must fill (default: its bounding box, when claimed)"},
    {"--allow-cavities", false, "interior voids of a box domain (I-CAVITY) are a warning, not a failure"},
    {"--strict", false, "warnings (I-UNREF; I-CAVITY with --allow-cavities) are failures"},
    {"--json", false, "print the result as JSON"},
    {"--histogram", true, "write a PNG histogram of the hexes' scaled Jacobian here"},
    {"--help", false, "this help"},
};
}  // namespace

int cmd_check(const std::vector<std::string>& argv) {
  const Args args(argv, kCheckOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref check MESH [--surface FILE...] [--tolerance T] [--surface-tolerance T2] [--domain BOX]\n"
                         "       [--allow-cavities] [--strict] [--json]\n"
                         "exit 0: no invariant fails (warnings are listed); 1: some fail (listed); 2: unreadable input or\n"
                         "bad usage",
                         kCheckOptions)
                   .c_str(),
               stdout);
    return 0;
  }
  if (args.positional().size() != 1) throw Error(ErrorKind::BadOption, "hexref check takes one MESH");
  if (args.has("--histogram") && !ends_with_png(*args.value("--histogram")))
    throw Error(ErrorKind::UnsupportedFormat, "cannot write '" + *args.value("--histogram") + "': the picture is a .png");
  const HexMesh mesh = read_hex_mesh(args.positional()[0]);
  CheckMeshOptions options;
  options.tolerance = args.number("--tolerance", 0);
  if (args.has("--tolerance") && !(options.tolerance > 0)) throw Error(ErrorKind::BadOption, "--tolerance must be positive");
  options.surface_tolerance = args.number("--surface-tolerance", 0);
  if (args.has("--surface-tolerance") && !(options.surface_tolerance > 0))
    throw Error(ErrorKind::BadOption, "--surface-tolerance must be positive");
  options.domain = domain_option(args);
  options.allow_cavities = args.has("--allow-cavities");
  options.strict = args.has("--strict");
  SurfaceExpectation expectation;
  const bool with_surfaces = args.has("--surface");
  if (with_surfaces) {
    std::vector<std::string> notes;
    const LoadedInput input = load_surfaces(args.values("--surface"), notes);
    expectation = surface_expectation(input);
  }
  const CheckMeshResult result = check_mesh(mesh, with_surfaces ? &expectation : nullptr, options);
  if (args.has("--histogram"))
    write_quality_histogram_png(*args.value("--histogram"), bin_scaled_jacobians(scaled_jacobians(mesh)));
  if (args.has("--json")) {
    const nlohmann::json j = check_json(args.positional()[0], mesh, result, with_surfaces);
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %zu hexes, %zu vertices, %zu hanging nodes\n", args.positional()[0].c_str(), mesh.hexes.size(),
                mesh.vertices.size(), mesh.hanging.size());
    for (const auto& r : result.invariants) {
      const char* status = r.ok() ? "ok" : r.fails(result.strict) ? "FAILED" : "WARN";
      std::printf("%-8s %-6s %lld checked, %lld violations: %s\n", r.id.c_str(), status,
                  (long long)r.checked, (long long)r.violations, r.description.c_str());
      for (const auto& e : r.examples) std::printf("           %s\n", e.detail.c_str());
    }
    if (with_surfaces)
      std::printf("distances: mesh to surface %.6g (tolerance %.6g), surface to mesh %.6g (surface tolerance %.6g)\n",
                  result.max_distance_mesh_to_surface, result.tolerance, result.max_distance_surface_to_mesh,
                  result.surface_tolerance);
    const int64_t warnings = result.warnings();
    if (!result.ok()) std::printf("some invariants do not hold\n");
    else if (warnings == 0) std::printf("all invariants hold\n");
    else std::printf("no invariant fails; %lld warning%s (WARN above; --strict makes warnings failures)\n",
                     (long long)warnings, warnings == 1 ? "" : "s");
  }
  return result.ok() ? 0 : 1;
}

}  // namespace hexref::cli
