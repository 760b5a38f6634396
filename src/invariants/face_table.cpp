#include "invariants/face_table.h"

#include "core/huge_pages.h"
#include "core/parallel.h"

#include <algorithm>
#include <climits>

#include "core/error.h"

namespace hexref {

namespace {
// A 5-comparator sorting network: branch-free on 4 ids (std::sort's loop dominated the table's build).
FaceTable::Key sorted_face(const Hex& h, int f) {
  FaceTable::Key k;
  for (int i = 0; i < 4; ++i) k[i] = h[kHexFaces[f][i]];
  auto order = [&](int i, int j) {
    const uint32_t lo = std::min(k[i], k[j]), hi = std::max(k[i], k[j]);
    k[i] = lo, k[j] = hi;
  };
  order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  return k;
}
uint32_t smallest_id(const Hex& h, int f) {
  const auto& c = kHexFaces[f];
  return std::min(std::min(h[c[0]], h[c[1]]), std::min(h[c[2]], h[c[3]]));
}
bool rest_less(const FaceTable::Entry& a, const FaceTable::Entry& b) {
  if (a.rest[0] != b.rest[0]) return a.rest[0] < b.rest[0];
  if (a.rest[1] != b.rest[1]) return a.rest[1] < b.rest[1];
  if (a.rest[2] != b.rest[2]) return a.rest[2] < b.rest[2];
  return a.slot < b.slot;
}

// Per vertex: touched by hexes of two or more regions (empty when the mesh has no regions: keep every face).
std::vector<char> region_boundary_vertices(const HexMesh& mesh, uint32_t max_id) {
  std::vector<char> mixed;
  if (mesh.region.size() != mesh.hexes.size() || mesh.hexes.empty()) return mixed;
  std::vector<int32_t> first(size_t(max_id) + 1, INT32_MIN);
  mixed.assign(size_t(max_id) + 1, 0);
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (uint32_t v : mesh.hexes[e]) {
      if (first[v] == INT32_MIN) first[v] = mesh.region[e];
      else if (first[v] != mesh.region[e]) mixed[v] = 1;
    }
  // A hanging node lies on its masters' coarse face or edge, so it may be a corner of a finer face between two
  // regions under that coarse face (face_coverage.h) without touching the coarse hex: it inherits its masters'.
  for (const HangingNode& h : mesh.hanging) {
    if (h.vertex > max_id || h.kind > 4) continue;
    for (int i = 0; i < h.kind; ++i)
      if (h.masters[i] <= max_id && mixed[h.masters[i]]) mixed[h.vertex] = 1;
  }
  return mixed;
}

}  // namespace

FaceTable::FaceTable(const HexMesh& mesh, Faces which) {
  if (mesh.hexes.size() * 6 > UINT32_MAX) throw Error(ErrorKind::ResourceLimit, "face table: more than 2^32 hex faces");
  uint32_t max_id = 0;
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h) max_id = std::max(max_id, v);
  const std::vector<char> mixed = which == Faces::RegionBoundaries ? region_boundary_vertices(mesh, max_id)
                                                                   : std::vector<char>{};
  auto kept = [&](const Hex& h, int f) {
    if (mixed.empty()) return true;
    for (int i = 0; i < 4; ++i)
      if (!mixed[h[kHexFaces[f][i]]]) return false;
    return true;
  };
  size_t faces = mixed.empty() ? mesh.hexes.size() * 6 : 0;
  if (!mixed.empty())
    for (const Hex& h : mesh.hexes)
      for (int f = 0; f < 6; ++f) faces += kept(h, f);
  // Minimum ids per face, to bucket; sparse ids get a dense rank (order-preserving) instead of id buckets.
  size_t buckets = mesh.hexes.empty() ? 0 : size_t(max_id) + 1;
  if (buckets > 4 * (faces + mesh.vertices.size()) + 1024) {
    ids_.reserve(faces);
    for (const Hex& h : mesh.hexes)
      for (int f = 0; f < 6; ++f)
        if (kept(h, f)) ids_.push_back(smallest_id(h, f));
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
    ids_.shrink_to_fit();
    buckets = ids_.size();
  }
  offsets_.assign(buckets + 1, 0);
  for (const Hex& h : mesh.hexes)
    for (int f = 0; f < 6; ++f)
      if (kept(h, f)) ++offsets_[bucket_of(smallest_id(h, f)) + 1];
  for (size_t b = 0; b < buckets; ++b) offsets_[b + 1] += offsets_[b];
  resize_huge(entries_, faces);
  {
    std::vector<uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (size_t e = 0; e < mesh.hexes.size(); ++e)
      for (int f = 0; f < 6; ++f) {
        if (!kept(mesh.hexes[e], f)) continue;
        const Key k = sorted_face(mesh.hexes[e], f);
        entries_[fill[bucket_of(k[0])]++] = Entry{{k[1], k[2], k[3]}, static_cast<uint32_t>(e * 6 + f)};
      }
  }
  parallel_for(IndexRange(0, buckets, 4096), [&](const IndexRange& r) {
    for (size_t b = r.begin(); b != r.end(); ++b)
      std::sort(entries_.begin() + offsets_[b], entries_.begin() + offsets_[b + 1], rest_less);
  });
  for_each_group([&](const Group& g) {
    if (g.size() == 1) singles_.push_back(g.begin);
  });
}

size_t FaceTable::bucket_of(uint32_t v) const {
  if (ids_.empty()) return v < offsets_.size() - 1 ? v : offsets_.size() - 1;
  const auto it = std::lower_bound(ids_.begin(), ids_.end(), v);
  return it != ids_.end() && *it == v ? size_t(it - ids_.begin()) : offsets_.size() - 1;
}

FaceTable::Group FaceTable::find(const Key& key) const {
  if (offsets_.empty()) return {key[0], 0, 0};
  const size_t b = bucket_of(key[0]);
  if (b == offsets_.size() - 1) return {key[0], 0, 0};
  const Entry probe{{key[1], key[2], key[3]}, 0};
  const auto lo = std::lower_bound(entries_.begin() + offsets_[b], entries_.begin() + offsets_[b + 1], probe, rest_less);
  auto hi = lo;
  while (hi != entries_.begin() + offsets_[b + 1] && same_rest(*hi, probe)) ++hi;
  return {key[0], static_cast<uint32_t>(lo - entries_.begin()), static_cast<uint32_t>(hi - entries_.begin())};
}

std::array<uint32_t, 4> FaceTable::cyclic(const HexMesh& mesh, const Entry& e) {
  const Hex& h = mesh.hexes[e.hex()];
  const int f = e.face();
  return {h[kHexFaces[f][0]], h[kHexFaces[f][1]], h[kHexFaces[f][2]], h[kHexFaces[f][3]]};
}

FaceTable::Pairing FaceTable::pairing(const HexMesh& mesh, const Entry& a, const Entry& b) {
  const auto p = cyclic(mesh, a), q = cyclic(mesh, b);
  int j = 0;
  while (j < 4 && q[j] != p[0]) ++j;
  if (j == 4) return Pairing::Crossed;
  auto at = [&](int i) { return q[(j + i) % 4]; };
  if (at(1) == p[1] && at(2) == p[2] && at(3) == p[3]) return Pairing::Same;
  if (at(1) == p[3] && at(2) == p[2] && at(3) == p[1]) return Pairing::Opposite;
  return Pairing::Crossed;
}

std::string FaceTable::shared_face_problem(const HexMesh& mesh, const Group& g) const {
  const Entry& first = entries_[g.begin];
  // The common case (a conforming interior face) decides on ids alone: no text is made for it.
  const Pairing two = g.size() == 2 ? pairing(mesh, first, entries_[g.begin + 1]) : Pairing::Crossed;
  if (g.size() == 2 && two == Pairing::Opposite) return {};
  const auto ids = [](const std::array<uint32_t, 4>& c) {
    return "(" + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + " " +
           std::to_string(c[3]) + ")";
  };
  const std::string face = "face " + ids(cyclic(mesh, first));
  if (g.size() == 2) {
    const Entry& second = entries_[g.begin + 1];
    const std::string hexes = " is used by hexes " + std::to_string(first.hex()) + " and " + std::to_string(second.hex());
    if (two == Pairing::Same) return face + hexes + " in the same cyclic order: a fold (both hexes lie on one side of it)";
    return face + hexes + " with different edges (hex " + std::to_string(second.hex()) + " has " +
           ids(cyclic(mesh, second)) + ")";
  }
  std::string out = face + " is used by " + std::to_string(g.size()) + " hexes:";
  for (uint32_t i = g.begin; i < g.end && i < g.begin + 8; ++i) out += " " + std::to_string(entries_[i].hex());
  return g.size() > 8 ? out + " ..." : out;
}

}  // namespace hexref
