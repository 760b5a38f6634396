// HexMesh: the output, and the input of `hexref check`.
//
// Node order is VTK_HEXAHEDRON (type 12), 0-based:
//
//        7-----------6        front face (0,1,2,3), far face (4,5,6,7),
//       /|          /|        vertex i+4 opposite vertex i,
//      4-----------5 |        lateral faces (0,1,5,4) (1,2,6,5) (2,3,7,6) (3,0,4,7).
//      | |         | |        Positive orientation: det[x1-x0, x3-x0, x4-x0] > 0;
//      | 3---------|-2        the unit cube below has all 8 corner determinants +1.
//      |/          |/
//      0-----------1          (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1)
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace hexref {

using Hex = std::array<uint32_t, 8>;

// The 6 faces of a hex, each listed counter-clockwise seen from outside the hex.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces = {{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
// The 12 edges of a hex.
inline constexpr std::array<std::array<int, 2>, 12> kHexEdges = {{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
// For each corner, its three neighbours ordered so that det[n0-c, n1-c, n2-c] > 0 on the unit cube.
inline constexpr std::array<std::array<int, 3>, 8> kCornerNeighbours = {{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

// A vertex that lies on an edge or face of a coarser element without being one of its corners.
struct HangingNode {
  uint32_t vertex = 0;
  uint8_t kind = 0;                 // 2: midpoint of masters[0..1]; 4: bilinear centre of masters[0..3]
  std::array<uint32_t, 4> masters{};
};

struct HexMesh {
  std::vector<Vec3> vertices;
  std::vector<Hex> hexes;
  std::vector<int32_t> region;   // per hex: 0 exterior, k >= 1 object k (input order); empty when unknown
  std::vector<int32_t> level;    // per hex: subdivision level; empty when unknown
  std::vector<HangingNode> hanging;
};

}  // namespace hexref
