// A PNG picture of a hex mesh cut by the plane z = const: each hex crossing the plane is drawn as the
// convex hull of its edges' crossings, filled with its region's colour and outlined, so cell sizes,
// adaptivity and the region interfaces can be seen at a glance. Floating point; deterministic.
#pragma once
#include <string>

#include "core/hex_mesh.h"

namespace hexref {

// z: the height of the cut plane; width: the picture's width in pixels (height follows the domain's aspect).
void write_cross_section_png(const std::string& path, const HexMesh& mesh, const Box3& domain, double z, int width);

}  // namespace hexref
