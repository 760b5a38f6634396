// include/hexref/io.h on io/hex_mesh_io.h and io/surface_readers.h / surface_writers.h.
#include "hexref/io.h"

#include "api/boundary.h"
#include "io/hex_mesh_io.h"
#include "io/surface_readers.h"
#include "io/surface_writers.h"

namespace hexref::api {

HexMesh read_hex_mesh(const std::string& path) {
  return api_detail::guarded([&] { return api_detail::to_public(hexref::read_hex_mesh(path)); });
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh) {
  api_detail::guarded([&] { hexref::write_hex_mesh(path, api_detail::to_internal(mesh)); });
}

Surface read_surface(const std::string& path) {
  return api_detail::guarded([&] {
    ReadNotes notes;
    return api_detail::to_public(hexref::read_surface(path, notes), path);
  });
}

void write_surface(const std::string& path, const Surface& surface) {
  api_detail::guarded([&] { hexref::write_surface(path, api_detail::to_internal(surface)); });
}

}  // namespace hexref::api
