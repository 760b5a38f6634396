#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "io/surface_readers.h"
#include "report/json_values.h"

namespace hexref::cli {

LoadedInput load_surfaces(const std::vector<std::string>& files, std::vector<std::string>& read_notes) {
  return prepare_objects(read_surfaces(files, read_notes));
}

std::vector<std::pair<std::string, SurfaceMesh>> read_surfaces(const std::vector<std::string>& files,
                                                               std::vector<std::string>& read_notes) {
  if (files.empty()) throw Error(ErrorKind::BadOption, "no input surface given");
  std::vector<std::pair<std::string, SurfaceMesh>> read;
  for (const std::string& f : files) {
    ReadNotes notes;
    SurfaceMesh mesh = read_surface(f, notes);
    std::string note = f + ": " + notes.format;
    if (notes.polygons_triangulated) note += ", " + std::to_string(notes.polygons_triangulated) + " polygons fan-triangulated";
    if (notes.vertices_welded) note += ", " + std::to_string(notes.vertices_welded) + " vertices welded";
    if (notes.unreferenced_vertices) note += ", " + std::to_string(notes.unreferenced_vertices) + " unreferenced vertices dropped";
    read_notes.push_back(note);
    read.emplace_back(f, std::move(mesh));
  }
  return read;
}

namespace {

const std::vector<OptionSpec> kInfoOptions = {
    {"--json", false, "print JSON instead of text"},
    {"--help", false, "this help"},
};

}  // namespace

int cmd_info(const std::vector<std::string>& argv) {
  const Args args(argv, kInfoOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref info FILE... [--json]", kInfoOptions).c_str(), stdout);
    return 0;
  }
  std::vector<std::string> notes;
  const LoadedInput input = load_surfaces(args.positional(), notes);
  const nlohmann::json j = objects_json(input, notes);
  if (args.has("--json")) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  for (const auto& n : notes) std::printf("read %s\n", n.c_str());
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
