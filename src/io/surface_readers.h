// Reading triangle surfaces: OFF, OBJ, STL (ascii and binary), PLY (ascii, binary little/big endian).
//
// Arithmetic: none beyond number conversion. Decimal text becomes double through std::from_chars
// (correctly rounded, locale-independent); binary float32/float64 become double exactly. No geometric
// decision is taken here. Polygons are fan-triangulated (v0, vi, vi+1) and counted in ReadNotes.
//
// Every failure is a hexref::Error naming the file and, where there is one, the line and the element:
//   Unreadable        cannot open, or a directory
//   EmptyInput        no triangles (including an empty or whitespace-only file)
//   Truncated         the file ends before its declared counts (checked before anything is allocated)
//   Garbage           unparsable token, header nonsense, face with < 3 corners, vertex index out of range
//   UnsupportedFormat unknown extension, unknown PLY format line
//   NonFinite         NaN or infinite coordinate (gives the 0-based vertex index)
//   ResourceLimit     more than 2^32-1 vertices
// Faces with repeated indices are kept: validation reports them later.
#pragma once
#include <string>
#include <string_view>

#include "core/surface.h"

namespace hexref {

// Reads `path`; the format is chosen by its extension (.off .obj .stl .ply, case-insensitive).
// STL: binary when the size equals 84 + 50 n (n from the header) or the file does not start with
// "solid"; ascii otherwise. Vertex and line numbers in messages: vertices and faces 0-based, lines 1-based.
SurfaceMesh read_surface(const std::string& path, ReadNotes& notes);

// The same from bytes in memory; `name` is used for the extension and in messages.
SurfaceMesh read_surface_from_bytes(std::string_view bytes, const std::string& name, ReadNotes& notes);

}  // namespace hexref
