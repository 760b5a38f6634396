// Triangle surfaces as read from files, and the objects (connected components) the mesher works on.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace hexref {

using Tri = std::array<uint32_t, 3>;

struct SurfaceMesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> triangles;
};

// What a reader had to do to produce the SurfaceMesh (reported, never silent).
struct ReadNotes {
  std::string format;                // "off", "obj", "stl-ascii", "stl-binary", "ply-ascii", "ply-binary-le", "ply-binary-be"
  int64_t polygons_triangulated = 0; // polygons with more than 3 corners fan-triangulated
  int64_t vertices_welded = 0;       // STL: vertices merged because their coordinates were bit-identical
  int64_t unreferenced_vertices = 0; // vertices no triangle uses (dropped when objects are formed)
};

// One object: one connected component of one input file, with its own compact vertex numbering.
struct SurfaceObject {
  std::string file;
  int component = 0;                   // index of the component inside its file (0-based, in order of first triangle)
  std::vector<int64_t> source_triangle; // for each triangle, its index in the file
  std::vector<int64_t> source_vertex;   // for each vertex, its index in the file (messages name file indices)
  SurfaceMesh mesh;
};

}  // namespace hexref
