// Writing triangle surfaces, for the bundled examples and for tests.
//
// Arithmetic: doubles are printed with "%.17g", which reads back to the same double (OFF, OBJ, PLY
// round-trip exactly). Binary STL stores float32: coordinates are rounded to nearest float, so an STL
// round trip is exact only for coordinates that are already floats. STL normals are computed in float
// from the rounded corners (unit length, or zero for a degenerate triangle); readers ignore them.
#pragma once
#include <string>

#include "core/surface.h"

namespace hexref {

// Format by extension: .off, .obj, .stl (binary, little endian), .ply (ascii), case-insensitive.
// Throws Error(UnsupportedFormat) for another extension, Error(WriteFailed) when the file cannot be written.
void write_surface(const std::string& path, const SurfaceMesh& mesh);

}  // namespace hexref
