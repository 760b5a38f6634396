// Paper step S2: an object is one connected component of one input file.
// Connectivity is through shared vertex indices (not coordinates: coincident but distinct vertices of two
// components make them touch, which validation reports as ObjectsIntersect). Integer work only.
#pragma once
#include <string>
#include <vector>

#include "core/surface.h"

namespace hexref {

// Components are numbered in order of their first triangle; each gets a compact vertex numbering in order
// of first use by its triangles, with source_triangle / source_vertex mapping back to the file's indices.
// Unreferenced vertices are dropped. Throws Garbage when a triangle refers to a vertex that does not exist.
std::vector<SurfaceObject> split_components(const std::string& file, const SurfaceMesh& mesh);

}  // namespace hexref
