// Paper step S31, the vertex hash of the final split: every vertex is keyed by what it is made from, so no vertex
// is ever created twice and two cells sharing a face split it identically (the mesh conforms by construction).
//  - a lattice point by its lattice key (lattice.h; on a hex scaffold the same key from every block);
//  - a cut point by the lattice edge it lies on (the keys of its two ends);
//  - an edge midpoint of a cut piece by its two vertex ids, a face centroid by the sorted ids of its polygon.
// Ids are handed out in creation order, so the order of the calls (fixed by the leaf order) decides the mesh.
//
// Arithmetic: positions are floating point, computed once, when the key is first met (the creator's formula).
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/flat_map.h"
#include "core/vec3.h"
#include "subdivide/lattice.h"

namespace hexref {

class VertexHash {
 public:
  // Appends every vertex to `vertices` (the mesh's); `expected_lattice_points` only sizes the lattice map.
  VertexHash(const Lattice& lattice, std::vector<Vec3>& vertices, size_t expected_lattice_points);

  // A vertex no key names (a piece centre, a template's inner point).
  uint32_t add(const Vec3& p) {
    vertices_.push_back(p);
    return static_cast<uint32_t>(vertices_.size() - 1);
  }
  // The vertex of lattice point p of `block`, created at the lattice's position when first asked for.
  uint32_t lattice_point(uint32_t block, LatticeIndex p) {
    auto [id, fresh] = lattice_ids_.try_emplace(lattice_.key(block, p), 0);
    if (fresh) *id = add(lattice_.point(block, p));
    return *id;
  }
  // The vertex of lattice point p if one was made (hanging-node search: never creates).
  bool find_lattice_point(uint32_t block, LatticeIndex p, uint32_t& id) const {
    const uint32_t* found = lattice_ids_.find(lattice_.key(block, p));
    if (!found) return false;
    id = *found;
    return true;
  }
  // The vertex on the lattice edge between the points of keys lo < hi; position() is called once, at creation.
  template <class Position>
  uint32_t lattice_edge_point(uint64_t lo, uint64_t hi, Position&& position) {
    auto [id, fresh] = edge_ids_.try_emplace({lo, hi}, 0);
    if (fresh) *id = add(position());
    return *id;
  }
  uint32_t edge_midpoint(uint32_t a, uint32_t b);                  // of two vertices, either order
  uint32_t face_centroid(const std::vector<uint32_t>& polygon);    // vertex average, any rotation or order of ids
  Vec3 average(const std::vector<uint32_t>& ids) const;

  // After the split only lattice points are looked up: the other maps' memory is given back.
  void release_derived();
  void release_lattice();

 private:
  using Key2 = std::pair<uint64_t, uint64_t>;
  static constexpr uint64_t kNoKey = ~uint64_t(0);  // lattice keys use 63 bits and ids are < 2^32 - 1: never a key
  // A face of 5 to kMax sorted ids, inline (faces of cut pieces have few vertices); n > kMax marks an empty slot.
  struct SmallFace {
    static constexpr size_t kMax = 10;
    std::array<uint32_t, kMax> ids;
    uint32_t n;
    bool operator==(const SmallFace& o) const {
      if (n != o.n) return false;
      return n > kMax || std::equal(ids.begin(), ids.begin() + n, o.ids.begin());
    }
  };
  struct SmallFaceHash {
    size_t operator()(const SmallFace& f) const {
      uint64_t h = f.n;
      for (uint32_t i = 0; i < f.n && i < SmallFace::kMax; ++i) h = mix64(h ^ f.ids[i]);
      return h;
    }
  };
  // A face of at most 4 sorted ids, padded with UINT32_MAX (a face has >= 3 ids: never all padding).
  using Quad4 = std::array<uint32_t, 4>;
  static constexpr Quad4 kNoQuad = {UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX};
  struct Quad4Hash {
    size_t operator()(const Quad4& q) const { return mix64((uint64_t(q[0]) << 32 | q[1]) ^ mix64(uint64_t(q[2]) << 32 | q[3])); }
  };
  struct VectorHash {
    size_t operator()(const std::vector<uint32_t>& v) const {
      size_t h = v.size();
      for (uint32_t x : v) h = h * 0x100000001B3ull ^ x;
      return h;
    }
  };

  const Lattice& lattice_;
  std::vector<Vec3>& vertices_;
  FlatMap<uint64_t, uint32_t, Hash64> lattice_ids_{kNoKey};
  FlatMap<Key2, uint32_t, HashPair64> edge_ids_{{kNoKey, kNoKey}};
  FlatMap<uint64_t, uint32_t, Hash64> edge_midpoints_{kNoKey};  // (a << 32) | b, a <= b
  FlatMap<Quad4, uint32_t, Quad4Hash> quad_centroids_{kNoQuad};
  FlatMap<SmallFace, uint32_t, SmallFaceHash> face_centroids_{SmallFace{{}, UINT32_MAX}};
  std::unordered_map<std::vector<uint32_t>, uint32_t, VectorHash> large_face_centroids_;  // > kMax ids
};

}  // namespace hexref
