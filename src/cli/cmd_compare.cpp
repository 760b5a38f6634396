// `hexref compare A B [--surface FILE...] [--json]`: two hex meshes of the same input side by side (S89's
// cross-check metrics): counts, per-region volume against the exact polyhedral volume, the oracle's invariants
// and interface distances, scaled Jacobians, inverted hexes. Exit 0 when both pass every invariant, else 1.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "input/read_surfaces.h"
#include "io/hex_mesh_io.h"
#include "report/oracle_json.h"
#include "tet2hex/mesh_summary.h"

namespace hexref::cli {

namespace {
const std::vector<OptionSpec> kCompareOptions = {
    {"--surface", true, "the input surface both meshes were made from (repeat for several files)", true},
    {"--json", false, "print JSON"},
    {"--help", false, "this help"},
};

std::string failed(const MeshSummary& s) {
  std::string out;
  for (const auto& r : s.check.invariants)
    if (!r.ok()) out += (out.empty() ? "" : ",") + r.id;
  return out.empty() ? "all ok" : out;
}
}  // namespace

int cmd_compare(const std::vector<std::string>& argv) {
  const Args args(argv, kCompareOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref compare A B [--surface FILE...] [--json]\nexit 0: both meshes pass every invariant; "
                         "1: one does not; 2: unreadable input or bad usage",
                         kCompareOptions)
                   .c_str(),
               stdout);
    return 0;
  }
  if (args.positional().size() != 2) throw Error(ErrorKind::BadOption, "hexref compare takes two meshes A B");
  const std::string fa = args.positional()[0], fb = args.positional()[1];
  const HexMesh a = read_hex_mesh(fa), b = read_hex_mesh(fb);
  const bool with_surfaces = args.has("--surface");
  LoadedInput input;
  if (with_surfaces) {
    std::vector<std::string> notes;
    input = load_surfaces(args.values("--surface"), notes);
  }
  const MeshSummary sa = summarize_mesh(a, with_surfaces ? &input : nullptr);
  const MeshSummary sb = summarize_mesh(b, with_surfaces ? &input : nullptr);
  const bool ok = sa.check.ok() && sb.check.ok();
  if (args.has("--json")) {
    const nlohmann::json j = compare_json(fa, sa, fb, sb, with_surfaces);
    std::printf("%s\n", j.dump(2).c_str());
    return ok ? 0 : 1;
  }
  std::printf("%-28s %22s %22s\n", "", "A", "B");
  std::printf("%-28s %22s %22s\n", "file", fa.substr(fa.size() > 22 ? fa.size() - 22 : 0).c_str(),
              fb.substr(fb.size() > 22 ? fb.size() - 22 : 0).c_str());
  std::printf("%-28s %22zu %22zu\n", "hexes", sa.hexes, sb.hexes);
  std::printf("%-28s %22zu %22zu\n", "vertices", sa.vertices, sb.vertices);
  std::printf("%-28s %22zu %22zu\n", "hanging nodes", sa.hanging, sb.hanging);
  std::printf("%-28s %22s %22s\n", "invariants", failed(sa).c_str(), failed(sb).c_str());
  std::printf("%-28s %22lld %22lld\n", "inverted", (long long)sa.jacobians.inverted, (long long)sb.jacobians.inverted);
  std::printf("%-28s %22.6f %22.6f\n", "min scaled Jacobian", sa.jacobians.min_scaled_jacobian,
              sb.jacobians.min_scaled_jacobian);
  std::printf("%-28s %22.6f %22.6f\n", "mean scaled Jacobian", sa.jacobians.mean_scaled_jacobian,
              sb.jacobians.mean_scaled_jacobian);
  std::printf("%-28s %22lld %22lld\n", "invalid inside (corners ok)", (long long)sa.jacobians.invalid_interior,
              (long long)sb.jacobians.invalid_interior);
  std::printf("%-28s %22.6f %22.6f\n", "min distortion (certified)", sa.jacobians.min_distortion,
              sb.jacobians.min_distortion);
  const size_t regions = std::max(sa.regions.size(), sb.regions.size());
  auto row = [](const std::string& label, const char* fmt, double x, double y) {
    std::printf("%-28s ", label.c_str());
    std::printf(fmt, x);
    std::printf(" ");
    std::printf(fmt, y);
    std::printf("\n");
  };
  for (size_t r = 0; r < regions; ++r) {
    const double va = r < sa.regions.size() ? sa.regions[r].mesh : 0, vb = r < sb.regions.size() ? sb.regions[r].mesh : 0;
    const std::string name = "region " + std::to_string(r);
    row(name + " volume", "%22.10g", va, vb);
    if (with_surfaces) {
      const double ea = r < sa.regions.size() ? sa.regions[r].exact : NAN, eb = r < sb.regions.size() ? sb.regions[r].exact : NAN;
      row(name + " exact (own box)", "%22.10g", ea, eb);
      row(name + " relative error", "%22.3e", (va - ea) / std::fabs(ea), (vb - eb) / std::fabs(eb));
    }
  }
  if (with_surfaces) {
    std::printf("%-28s %22.6g %22.6g\n", "distance mesh to surface", sa.check.max_distance_mesh_to_surface,
                sb.check.max_distance_mesh_to_surface);
    std::printf("%-28s %22.6g %22.6g\n", "distance surface to mesh", sa.check.max_distance_surface_to_mesh,
                sb.check.max_distance_surface_to_mesh);
  }
  if (sb.hexes) std::printf("%-28s %22.4f\n", "hexes A / B", double(sa.hexes) / double(sb.hexes));
  return ok ? 0 : 1;
}

}  // namespace hexref::cli
