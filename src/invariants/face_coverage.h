// Coarse faces covered by finer faces through declared hanging nodes (I-CONF's coverage rule, shared by the
// interface builders so that an interface running under a coarse face is still seen).
//
// A face used by one hex is covered
//   4:1 when a hanging face centre is declared on it and hanging midpoints on its 4 edges, and the 4 quads
//       (corner, edge node, centre, edge node) are each a face of one hex (the 2:1-balanced octree, S32, S58);
//   2:1 when hanging midpoints are declared on two opposite edges and the 2 quads they cut it into are each a
//       face of one hex (boundary merging, S59: a merged 2x1x1 block beside unmerged neighbours).
// Arithmetic: combinatorial (vertex ids and the declared constraints only).
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/hex_mesh.h"
#include "invariants/face_table.h"

namespace hexref {

struct FaceCover {
  uint32_t coarse = 0;               // entry index (FaceTable::entries) of the coarse face
  std::array<uint32_t, 4> fine{};    // entry indices of the finer faces; the first `count` are used
  int count = 0;                     // 4 or 2
};

// In ascending order of the coarse face's key (the table's group order).
std::vector<FaceCover> covered_faces(const HexMesh& mesh, const FaceTable& faces);

// The mesh's boundary: the faces used by one hex and not in a cover (neither coarse nor finer), as entry
// indices in the table's group order.
std::vector<uint32_t> open_faces(const HexMesh& mesh, const FaceTable& faces);

// A mesh's face table with its covers and open faces, made once for the checks that read them all (`hexref
// check`: I-CONF, the box boundary, I-VOL), so that no check repeats the search for covers.
struct MeshFaces {
  explicit MeshFaces(const HexMesh& mesh);
  FaceTable table;
  std::vector<FaceCover> covers;  // covered_faces(mesh, table)
  std::vector<uint32_t> open;     // open_faces(mesh, table)
};

// The edge a-b cut at its declared hanging midpoints, recursively (a coarse edge beside finer faces): appends
// the pieces to `out` as (min id, max id) pairs. Without hanging nodes, the edge itself.
class HangingEdges {
 public:
  explicit HangingEdges(const HexMesh& mesh);
  void split(uint32_t a, uint32_t b, std::vector<std::pair<uint32_t, uint32_t>>& out) const;

 private:
  std::vector<std::pair<std::pair<uint32_t, uint32_t>, uint32_t>> midpoint_;  // sorted by edge
};

}  // namespace hexref
