// Reading and writing hex meshes and surfaces, the format chosen by the file's extension (spec/formats.md).
// Hex meshes: .vtu .vtk .msh (Gmsh 4.1) .inp .mesh .hex; hanging nodes other formats cannot carry go to a sidecar
// <path>.hanging.txt. Surfaces: read .off .obj .stl .ply; write .off .obj .ply .stl. Writing is atomic: on failure
// nothing is created or replaced. Every failure throws hexref::api::Error.
#pragma once
#include <string>

#include "hexref/types.h"

namespace hexref::api {

HEXREF_API HexMesh read_hex_mesh(const std::string& path);
HEXREF_API void write_hex_mesh(const std::string& path, const HexMesh& mesh);
// One file may hold several closed components; they stay one Surface (hexref splits them into objects).
HEXREF_API Surface read_surface(const std::string& path);
HEXREF_API void write_surface(const std::string& path, const Surface& surface);

}  // namespace hexref::api
