// Readers for scalar volumes (paper S4): MetaImage (.mhd with a raw file, .mha with the data attached),
// NRRD (.nrrd / .nhdr; encodings raw, gzip and ascii), legacy VTK STRUCTURED_POINTS (.vtk, ASCII and BINARY) and
// VTK XML ImageData (.vti: ascii, inline base64 binary, appended raw or base64; zlib-compressed blocks too).
// Samples: signed and unsigned 8/16/32-bit integers, 32/64-bit floats, either byte order. Spacing and origin
// are honoured; orientations other than the axes (a non-diagonal direction matrix) are refused.
//
// Errors (hexref::Error, exit 2, nothing written): Unreadable (cannot open), Garbage (a bad or contradictory
// header: a missing or malformed field, sizes that do not match the data), Truncated (fewer data bytes or
// values than the header promises), UnsupportedFormat (a known feature hexref does not read: an unknown
// extension or sample type, several components, a rotated grid), NonFinite (a NaN or infinite sample),
// EmptyInput (a grid with no sample).
// Arithmetic: bytes to doubles, exact for every supported sample type.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/scalar_type.h"
#include "levelset/scalar_volume.h"

namespace hexref {

// Dispatches on the extension: .mhd .mha .nrrd .nhdr .vtk .vti (case-insensitive).
ScalarVolume read_volume(const std::string& path);
bool is_volume_file(const std::string& path);

ScalarVolume read_metaimage(const std::string& path);
ScalarVolume read_nrrd(const std::string& path);
ScalarVolume read_vtk_structured_points(const std::string& path);
ScalarVolume read_vti(const std::string& path);

// Decodes exactly `count` samples from the front of `bytes` (Truncated when there are fewer bytes).
std::vector<double> decode_samples(const std::string& bytes, size_t offset, ScalarType type, bool big_endian,
                                   int64_t count, const std::string& file);
// zlib or gzip stream (detected from its header) to bytes; Garbage when the stream is corrupt or does not give
// exactly `expected` bytes (expected < 0: any length).
std::string inflate_bytes(const std::string& compressed, int64_t expected, const std::string& file);

}  // namespace hexref
