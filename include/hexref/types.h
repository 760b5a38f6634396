// The plain types at hexref's public boundary (no CGAL, GMP, TBB or JSON library types).
//
// Units: coordinates are in model units (whatever the surfaces are in); hexref never rescales.
// Hex node order: VTK_HEXAHEDRON (type 12), 0-based:
//
//        7-----------6        front face (0,1,2,3), far face (4,5,6,7), vertex i+4 opposite vertex i.
//       /|          /|        Positive orientation: det[x1-x0, x3-x0, x4-x0] > 0 (the unit cube
//      4-----------5 |        (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1) is positive).
//      | 3---------|-2
//      |/          |/
//      0-----------1
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexref/export.h"

namespace hexref::api {

using Point = std::array<double, 3>;           // x, y, z in model units
using Hex = std::array<std::int64_t, 8>;       // 0-based vertex indices, VTK order (above)
using Triangle = std::array<std::int64_t, 3>;  // 0-based vertex indices; outward orientation is not required

// A vertex on an edge or face of a coarser hex without being one of its corners (hexref's adaptive meshes).
struct HangingNode {
  std::int64_t vertex = 0;
  int kind = 2;                        // 2: midpoint of masters[0..1]; 4: bilinear centre of masters[0..3]
  std::array<std::int64_t, 4> masters{};
};

// N points, M hexes; regions: M values (0 the exterior, k >= 1 object k in input order) or empty when unknown.
struct HexMesh {
  std::vector<Point> points;
  std::vector<Hex> hexes;
  std::vector<std::int32_t> regions;
  std::vector<HangingNode> hanging;
};

// One closed triangle surface (one or more closed components). name: for messages and reports (e.g. the file).
struct Surface {
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  std::string name;
};

// Every failure: bad input (named by `kind`, spec/errors.md: "non-manifold-edge", "garbage", "bad-option", ...),
// refused resources, I/O. The message names the file and the element.
class HEXREF_API Error : public std::runtime_error {
 public:
  Error(std::string kind, const std::string& message, int exit_code);
  ~Error() override;  // out of line: the class's type information lives in the library
  const std::string& kind() const noexcept { return kind_; }
  int exit_code() const noexcept { return exit_code_; }  // what `hexref` exits with for it (2 bad input, 3 resources)

 private:
  std::string kind_;
  int exit_code_;
};

HEXREF_API const char* version();  // "MAJOR.MINOR.PATCH" of the library linked (compare HEXREF_VERSION_STRING)

}  // namespace hexref::api
