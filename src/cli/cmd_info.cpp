#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/levelset_cli.h"
#include "core/error.h"
#include "input/read_surfaces.h"
#include "report/json_values.h"

namespace hexref::cli {

namespace {

const std::vector<OptionSpec> kInfoOptions = with_level_set_options({
    {"--json", false, "print JSON instead of text"},
    {"--write-surface", true, "with --volume / --level-set: write each isovalue's surface here (once per --iso; for hexref check --surface)", true},
    {"--help", false, "this help"},
});

// Per isovalue: what was extracted and what was kept (spec/levelset.md).
void print_level_sets(const nlohmann::json& ls) {
  for (const auto& s : ls["surfaces"]) {
    const auto& e = s["extracted"];
    const auto& k = s["kept"];
    std::printf("iso %.10g: extracted %lld triangles, %lld components, genus %lld (chi %lld); kept %lld triangles, "
                "%lld components, genus %lld, volume %.6g; %lld ambiguous faces, %lld tunnel cells\n",
                s["iso"].get<double>(), (long long)e["triangles"].get<int64_t>(), (long long)e["components"].get<int64_t>(),
                (long long)e["genus"].get<int64_t>(), (long long)e["euler"].get<int64_t>(),
                (long long)k["triangles"].get<int64_t>(), (long long)k["components"].get<int64_t>(),
                (long long)k["genus"].get<int64_t>(), k["volume"].get<double>(),
                (long long)s["contour"]["ambiguous_faces"].get<int64_t>(),
                (long long)s["contour"]["tunnel_cells"].get<int64_t>());
  }
}

}  // namespace

int cmd_info(const std::vector<std::string>& argv) {
  const Args args(argv, kInfoOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref info FILE... | --volume V --iso X... | --level-set NAME [--json]", kInfoOptions).c_str(), stdout);
    return 0;
  }
  check_write_surface_usage(args);
  std::vector<std::string> notes;
  LevelSetLoad level_set;  // spec/levelset.md: --volume / --level-set instead of surface files
  if (level_set_requested(args)) level_set = load_level_set(args);
  else level_set.input = load_surfaces(args.positional(), notes);
  const LoadedInput& input = level_set.input;
  notes.insert(notes.end(), level_set.notes.begin(), level_set.notes.end());
  if (args.has("--write-surface")) write_level_set_surfaces(args.values("--write-surface"), input);
  nlohmann::json j = objects_json(input, notes);
  if (!level_set.report.is_null()) j["level_set"] = level_set.report;
  if (args.has("--json")) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  for (const auto& n : notes) std::printf("read %s\n", n.c_str());
  if (!level_set.report.is_null()) print_level_sets(level_set.report);
  for (size_t k = 0; k < input.objects.size(); ++k) {
    const auto& t = input.info[k].topology;
    const auto& o = input.info[k].orientation;
    std::printf("object %zu (%s, component %d): %lld triangles, %lld vertices, chi %lld, genus %lld, volume %.10g, "
                "nesting depth %d\n",
                k + 1, input.objects[k].file.c_str(), input.objects[k].component, (long long)t.triangles,
                (long long)t.vertices, (long long)t.euler, (long long)t.genus, t.signed_volume, o.nesting_depth);
    std::printf("  bbox (%.6g, %.6g, %.6g) - (%.6g, %.6g, %.6g)", t.bbox.lo.x, t.bbox.lo.y, t.bbox.lo.z, t.bbox.hi.x,
                t.bbox.hi.y, t.bbox.hi.z);
    if (o.triangles_flipped_for_consistency || o.flipped_globally)
      std::printf("; repaired: %lld triangles flipped for consistency%s", (long long)o.triangles_flipped_for_consistency,
                  o.flipped_globally ? ", whole object flipped outward" : "");
    std::printf("\n");
  }
  std::printf("valid: %zu objects; checks: ", input.objects.size());
  for (size_t i = 0; i < input.validation.checks_passed.size(); ++i)
    std::printf("%s%s", i ? ", " : "", input.validation.checks_passed[i].c_str());
  std::printf("\n");
  return 0;
}

}  // namespace hexref::cli
