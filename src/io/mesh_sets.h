// The named parts of a hex mesh that solver formats carry (Exodus II element blocks, side sets, node sets):
// one block per region, the faces between two regions seen from each side, and the faces on each side of the box.
//
// Names: region 0 is "exterior", region k >= 1 "object_k" (an unknown region: "hexes"); the interface between
// regions a < b gives the side sets "<a>_to_<b>" (faces of a's hexes towards b) and "<b>_to_<a>", and the node set
// "<a>_and_<b>"; the box's faces give side and node sets "box_xmin", "box_xmax", "box_ymin", ... A coarse face under
// finer ones (hanging nodes, invariants/face_coverage.h) is one side of the coarse hex and the finer faces are
// sides of the finer hexes: each side of an interface lists what its own hexes show. A box face is an open face
// (used by one hex, not covered) whose 4 corners all sit exactly on that plane of the vertices' bounding box.
// Arithmetic: combinatorial, plus exact comparisons of coordinates with the bounding box.
// Order: sets by name kind (box faces, then interfaces by region pair), sides by (hex, local face) ascending,
// nodes ascending: the same mesh gives the same sets.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

struct HexSide {
  uint32_t hex = 0;
  uint8_t face = 0;  // local face of core/hex_mesh.h kHexFaces
  bool operator<(const HexSide& o) const { return hex != o.hex ? hex < o.hex : face < o.face; }
  bool operator==(const HexSide& o) const { return hex == o.hex && face == o.face; }
};

struct SideSet {
  std::string name;
  std::vector<HexSide> sides;
};

struct NodeSet {
  std::string name;
  std::vector<uint32_t> nodes;
};

struct MeshSets {
  std::vector<int32_t> regions;  // the regions present, ascending (one block each); {0} when the mesh has none
  std::vector<SideSet> side_sets;
  std::vector<NodeSet> node_sets;
};

std::string region_set_name(const HexMesh& mesh, int32_t region);  // "exterior", "object_k" or "hexes"
// Every non-empty set of the mesh (indices must be in range: io/hex_io_detail.h check_writable).
MeshSets mesh_sets(const HexMesh& mesh);

}  // namespace hexref
