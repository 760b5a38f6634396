// The bodies of the fuzz targets (fuzz/targets.def), plain functions so that the libFuzzer binaries and the
// regression replay (fuzz/regression_test.cpp, in the default build) run the same code.
// Contract of a driver: any input is fine; a hexref::Error is the expected answer to a bad one. Anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug: drivers let it escape.
#pragma once
#include <cstddef>
#include <cstdint>

namespace hexref::fuzz {

// read_surface_from_bytes, the format chosen by `name`'s extension.
int fuzz_surface_reader(const uint8_t* data, size_t size, const char* name);
// read_hex_mesh_from_bytes, the format chosen by `name`'s extension.
int fuzz_hex_reader(const uint8_t* data, size_t size, const char* name);
// `hexref check`: the input read as a mesh (format by `name`), then check_mesh without surfaces and, when the
// mesh is small, with a fixed sphere as the expected surface.
int fuzz_check_mesh(const uint8_t* data, size_t size, const char* name);
// `hexref mesh` on a tiny surface: the input read as a surface (format by `name`; at most kMaxTriangles),
// validated, then the whole pipeline at kLevels levels with full checks.
int fuzz_mesh_pipeline(const uint8_t* data, size_t size, const char* name);

inline constexpr size_t kMaxTriangles = 100;
inline constexpr int kLevels = 2;  // with one extra level: 2 or 3 (a run stays well under a second with ASan)

}  // namespace hexref::fuzz
