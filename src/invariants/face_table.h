// FaceTable: every hex face (6 per hex) keyed by its 4 vertex ids sorted ascending, grouped by key.
// Groups come in ascending lexicographic key order and, inside a group, in ascending (hex, local face)
// order: the iteration order of a std::map keyed by the sorted face filled hex by hex, face by face, so
// checkers built on it report the same ids and first examples in the same order.
//
// Storage: a counting sort by the smallest id (offsets per vertex) then a sort of each small bucket by the
// other 3 ids; an entry stores those 3 ids and hex * 6 + face in 16 bytes. Linear in the number of faces
// (buckets hold the faces around one vertex); buckets are sorted in parallel by a total order, so the table
// is identical for every thread count. Arithmetic: combinatorial only.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

class FaceTable {
 public:
  using Key = std::array<uint32_t, 4>;
  struct Entry {
    uint32_t rest[3];  // the sorted key without its smallest id (the bucket's vertex)
    uint32_t slot;     // hex * 6 + local face (kHexFaces)
    uint64_t hex() const { return slot / 6; }
    int face() const { return static_cast<int>(slot % 6); }
  };
  // A group: the entries [begin, end) of one key; `first` = key[0].
  struct Group {
    uint32_t first;
    uint32_t begin, end;
    uint32_t size() const { return end - begin; }
  };

  // Which faces the table holds. RegionBoundaries: only faces whose 4 vertices all touch hexes of two or more
  // regions, a superset of the faces between two regions that keeps or drops each key with all its entries
  // (the test reads the face's vertices only), so groups whose hexes differ in region are exactly those of
  // the full table; for the interface builders (a fraction of the memory). A hanging node counts as touching
  // two regions when one of its masters does, so the finer faces under a coarse interface face are kept too
  // (face_coverage.h). All when regions are absent.
  enum class Faces { All, RegionBoundaries };
  // Any ids (a mesh read by `hexref check` may name missing vertices); throws ResourceLimit beyond 2^32 faces.
  explicit FaceTable(const HexMesh& mesh, Faces which = Faces::All);

  const std::vector<Entry>& entries() const { return entries_; }
  Key key(const Group& g) const {
    const Entry& e = entries_[g.begin];
    return {g.first, e.rest[0], e.rest[1], e.rest[2]};
  }
  // Calls fn(group) for every key in ascending order.
  template <class Fn>
  void for_each_group(Fn&& fn) const {
    for (size_t b = 0; b + 1 < offsets_.size(); ++b)
      for (uint32_t i = offsets_[b]; i < offsets_[b + 1];) {
        uint32_t j = i + 1;
        while (j < offsets_[b + 1] && same_rest(entries_[i], entries_[j])) ++j;
        fn(Group{bucket_vertex(b), i, j});
        i = j;
      }
  }
  // The entries of the groups of one entry (faces used by one hex: the boundary and the coarse and finer faces
  // around hanging nodes), in group order, so that their readers need not walk every group.
  const std::vector<uint32_t>& single_entries() const { return singles_; }
  // The group of a sorted key; size() == 0 when absent.
  Group find(const Key& key) const;
  // The face's vertex ids in kHexFaces order (cyclic, seen from outside its hex).
  static std::array<uint32_t, 4> cyclic(const HexMesh& mesh, const Entry& e);
  // How two hexes use one face (same 4 ids): a conforming interior face is used in opposite cyclic orders
  // (the hexes on opposite sides); the same order puts both hexes on one side (they overlap: a fold); Crossed:
  // the two quads on these 4 ids have different edges.
  enum class Pairing { Opposite, Same, Crossed };
  static Pairing pairing(const HexMesh& mesh, const Entry& a, const Entry& b);
  // I-CONF's finding for a group of two or more entries: empty when exactly two hexes use the face in opposite
  // orders, else the hexes and the face's ids (in the first hex's cyclic order) and what is wrong.
  std::string shared_face_problem(const HexMesh& mesh, const Group& g) const;

 private:
  static bool same_rest(const Entry& a, const Entry& b) {
    return a.rest[0] == b.rest[0] && a.rest[1] == b.rest[1] && a.rest[2] == b.rest[2];
  }
  uint32_t bucket_vertex(size_t b) const { return ids_.empty() ? static_cast<uint32_t>(b) : ids_[b]; }
  size_t bucket_of(uint32_t v) const;  // offsets_.size() - 1 when v has no bucket
  // Buckets are the ids 0..max id, or, when ids are sparse (far beyond the face count), the ids in ids_.
  std::vector<uint32_t> ids_;
  std::vector<uint32_t> offsets_;  // bucket b holds entries [offsets_[b], offsets_[b + 1])
  std::vector<Entry> entries_;
  std::vector<uint32_t> singles_;
};

}  // namespace hexref
