#include "fuzz/drivers.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "input/validate.h"
#include "invariants/check_mesh.h"
#include "io/hex_mesh_io.h"
#include "io/surface_readers.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref::fuzz {

namespace {

std::string_view bytes(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// The expected surface of the check target: a coarse sphere inside the unit cube (where the seeds' meshes are).
const SurfaceExpectation& sphere_expectation() {
  static const SurfaceExpectation e = [] {
    std::vector<std::pair<std::string, SurfaceMesh>> files;
    files.emplace_back("sphere.off", examples::icosphere({0.5, 0.5, 0.5}, 0.3, 1));
    const LoadedInput in = prepare_objects(std::move(files));
    SurfaceExpectation s;
    s.objects = in.objects;
    for (const auto& info : in.info) {
      s.nesting_depth.push_back(info.orientation.nesting_depth);
      s.euler.push_back(info.topology.euler);
    }
    return s;
  }();
  return e;
}

}  // namespace

int fuzz_surface_reader(const uint8_t* data, size_t size, const char* name) {
  try {
    ReadNotes notes;
    (void)read_surface_from_bytes(bytes(data, size), name, notes);
  } catch (const Error&) {
  }
  return 0;
}

int fuzz_hex_reader(const uint8_t* data, size_t size, const char* name) {
  try {
    (void)read_hex_mesh_from_bytes(bytes(data, size), name);
  } catch (const Error&) {
  }
  return 0;
}

int fuzz_check_mesh(const uint8_t* data, size_t size, const char* name) {
  HexMesh mesh;
  try {
    mesh = read_hex_mesh_from_bytes(bytes(data, size), name);
  } catch (const Error&) {
    return 0;
  }
  try {
    (void)check_mesh(mesh, nullptr, {});
    if (mesh.hexes.size() <= 512) (void)check_mesh(mesh, &sphere_expectation(), {});
  } catch (const Error&) {
  }
  return 0;
}

int fuzz_mesh_pipeline(const uint8_t* data, size_t size, const char* name) {
  try {
    ReadNotes notes;
    SurfaceMesh surface = read_surface_from_bytes(bytes(data, size), name, notes);
    if (surface.triangles.size() > kMaxTriangles) return 0;  // keeps one run short; the readers' fuzzers take big ones
    std::vector<std::pair<std::string, SurfaceMesh>> files;
    files.emplace_back(name, std::move(surface));
    const LoadedInput input = prepare_objects(std::move(files));
    const PipelineInput pin = make_pipeline_input(input, cube_around(domain_from_margin(input.objects, 0.1)));
    check_inside_domain(input.objects, pin.domain);
    MeshOptions options;
    options.levels = kLevels;
    options.extra_levels = 1;
    options.smooth.steps = 1;
    options.check = CheckLevel::Full;
    options.max_memory = uint64_t(512) << 20;  // as the CLI's guard: an absurd domain is refused, not allocated
    (void)run_mesh_pipeline(pin, options, {});
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace hexref::fuzz
