// The lattice of the subdivision (paper S22, S31): every vertex made by tri-linear splitting of the scaffold is a
// lattice point. A point is (block, i, j, k): scaffold hex `block` and integer local coordinates 0 <= i,j,k <= 2^levels.
// Lattice points are keyed combinatorially, so no vertex is ever created twice (S31), also across blocks.
//
// Two scaffolds:
//  - the cuboid (S22): one block, the domain box; key = the packed (i, j, k), position lo + i*h;
//  - a hex scaffold (S20-S21, e.g. the Voronoi one): blocks are general tri-linear hexes sharing faces, edges and
//    vertices. A point is keyed by the lowest-dimensional scaffold entity holding it and its coordinates in that
//    entity's canonical frame (vertex id; edge = sorted vertex pair, parameter from the smaller id; face = its id and
//    (s, t) from its smallest corner towards the smaller neighbour first; block interior = (block, i, j, k)), so two
//    blocks produce the same key, and the same position (computed from that entity alone), for a shared point.
//
// Arithmetic: positions in doubles, one formula per key, so a lattice point has one position whoever computes it.
// Cuboid: monotone in i, so lattice boxes never invert. Hex scaffold: nested lerps a + t (b - a) with dyadic t, so a
// point on a box face (all corners share a coordinate) keeps that coordinate exactly.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/vec3.h"

namespace hexref {

struct LatticeIndex {
  uint32_t i = 0, j = 0, k = 0;
  friend bool operator==(const LatticeIndex&, const LatticeIndex&) = default;
};

// A lattice point as one block sees it.
struct BlockPoint {
  uint32_t block = 0;
  LatticeIndex p;
};

// A conforming hex scaffold in doubles (positive corners, outer faces on the domain box): its hexes are the blocks.
struct HexScaffold {
  std::vector<Vec3> points;
  std::vector<Hex> hexes;  // VTK order
};
inline HexScaffold blocks_of(const HexMesh& mesh) { return {mesh.vertices, mesh.hexes}; }

class Lattice {
 public:
  Lattice() = default;
  Lattice(const Box3& domain, int levels);                                  // the cuboid: one block
  Lattice(const HexScaffold& scaffold, const Box3& domain, int levels);     // general tri-linear blocks
  int levels() const { return levels_; }
  uint32_t n() const { return n_; }
  const Box3& domain() const { return domain_; }
  uint32_t blocks() const { return multi_ ? static_cast<uint32_t>(scaffold_.hexes.size()) : 1u; }
  bool multi_block() const { return multi_; }
  // The largest block extent per axis (the cuboid: the domain size): leaf cells are at most this / 2^levels.
  Vec3 block_extent() const { return block_extent_; }

  uint64_t key(uint32_t block, LatticeIndex p) const { return multi_ ? entity_key(block, p) : cuboid_key(p); }
  Vec3 point(uint32_t block, LatticeIndex p) const { return multi_ ? entity_point(block, p) : cuboid_point(p); }
  // A box holding the closed cell lo..hi of `block` (cuboid: that box exactly; blocks: the bounding box of its 8
  // corner positions, which holds the tri-linear cell and every hex made from it: they lie in its convex hull).
  Box3 cell_bounds(uint32_t block, LatticeIndex lo, LatticeIndex hi) const;
  // Every block's view of the point (block, p), this one first; only this one for a point inside its block.
  void representations(uint32_t block, LatticeIndex p, std::vector<BlockPoint>& out) const;
  // p lies on a face, edge or corner of its block that another block shares.
  bool on_shared_boundary(uint32_t block, LatticeIndex p) const;

  // The cuboid's key and position (also the static view used by tests).
  static uint64_t cuboid_key(LatticeIndex p) { return (uint64_t(p.i) << 42) | (uint64_t(p.j) << 21) | uint64_t(p.k); }
  double coordinate(int axis, uint32_t index) const {
    if (index == n_) return domain_.hi[axis];  // the far side is the domain's own bound, exactly
    return domain_.lo[axis] + index * h_[axis];
  }
  Vec3 cuboid_point(LatticeIndex p) const { return {coordinate(0, p.i), coordinate(1, p.j), coordinate(2, p.k)}; }

  static constexpr int kMaxLevels = 20;       // cuboid: 21 bits per axis
  static constexpr int kMaxBlockLevels = 15;  // hex scaffold: 15 bits per coordinate in an entity key
  static constexpr uint32_t kMaxBlocks = (1u << 17) - 1;

 private:
  // Local frames of a block's faces and edges, and which blocks hold each scaffold entity.
  struct FaceFrame {
    uint32_t face = 0;          // scaffold face id
    uint8_t origin = 0;         // local corner (0..3 in the face's (u, v) order) at the canonical origin
    bool s_along_u = true;      // the canonical s axis runs along the face's first local axis
  };
  struct EdgeFrame {
    uint32_t edge = 0;
    bool reversed = false;      // the canonical parameter runs from the block's far end
  };
  struct Use {
    uint32_t block;
    uint8_t local;              // local corner (0..7), edge (0..11) or face (0..5)
  };
  uint64_t entity_key(uint32_t block, LatticeIndex p) const;
  Vec3 entity_point(uint32_t block, LatticeIndex p) const;
  void build_frames();

  Box3 domain_;
  int levels_ = 0;
  uint32_t n_ = 1;
  Vec3 h_;
  Vec3 block_extent_;
  bool multi_ = false;
  HexScaffold scaffold_;
  std::vector<std::array<uint32_t, 2>> edge_vertices_;  // sorted (smaller id first)
  std::vector<std::array<uint32_t, 4>> face_vertices_;  // canonical: origin, s-neighbour, opposite, t-neighbour
  std::vector<std::array<FaceFrame, 6>> block_faces_;
  std::vector<std::array<EdgeFrame, 12>> block_edges_;
  std::vector<std::vector<Use>> vertex_uses_, edge_uses_, face_uses_;
};

}  // namespace hexref
