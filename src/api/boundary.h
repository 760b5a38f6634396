// The public API's boundary (include/hexref/): plain public types to and from the library's own, checked on the
// way in (indices in range of the internal 32-bit ids, finite coordinates), and every failure as hexref::api::Error.
#pragma once
#include <array>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "core/hex_mesh.h"
#include "core/surface.h"
#include "hexref/types.h"

namespace hexref::api_detail {

HexMesh to_internal(const api::HexMesh& mesh);
api::HexMesh to_public(const hexref::HexMesh& mesh);
SurfaceMesh to_internal(const api::Surface& surface);
Box3 box_of(const std::array<api::Point, 2>& lo_hi);
api::Surface to_public(const SurfaceMesh& surface, const std::string& name);
// (name, surface) pairs as prepare_objects takes them; unnamed surfaces are "surface 1", "surface 2", ...
std::vector<std::pair<std::string, SurfaceMesh>> named_surfaces(const std::vector<api::Surface>& surfaces);

// Rethrows the exception in flight as api::Error (hexref::Error keeps its kind; out of memory is resource-limit).
[[noreturn]] void rethrow_public();

// Runs f, turning every exception into api::Error.
template <class F>
auto guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    rethrow_public();
  }
}

}  // namespace hexref::api_detail
