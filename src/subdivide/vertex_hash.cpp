#include "subdivide/vertex_hash.h"

#include <algorithm>

namespace hexref {

namespace {
// Swapping with a fresh map gives the memory back (clear() keeps it).
template <class Map>
void release(Map& map, Map empty) { std::swap(map, empty); }
}  // namespace

VertexHash::VertexHash(const Lattice& lattice, std::vector<Vec3>& vertices, size_t expected_lattice_points)
    : lattice_(lattice), vertices_(vertices) {
  lattice_ids_.reserve(expected_lattice_points);
}

uint32_t VertexHash::edge_midpoint(uint32_t a, uint32_t b) {
  if (a > b) std::swap(a, b);
  auto [id, fresh] = edge_midpoints_.try_emplace((uint64_t(a) << 32) | b, 0);
  if (fresh) *id = add(0.5 * (vertices_[a] + vertices_[b]));
  return *id;
}

uint32_t VertexHash::face_centroid(const std::vector<uint32_t>& face) {
  if (face.size() > SmallFace::kMax) {  // never seen in practice; kept general
    std::vector<uint32_t> key = face;
    std::sort(key.begin(), key.end());
    auto [it, fresh] = large_face_centroids_.emplace(std::move(key), 0);
    if (fresh) it->second = add(average(face));
    return it->second;
  }
  if (!face.empty() && face.size() <= 4) {  // most faces: a 16-byte key
    Quad4 key;
    key.fill(UINT32_MAX);
    std::copy(face.begin(), face.end(), key.begin());
    std::sort(key.begin(), key.begin() + face.size());
    auto [id, fresh] = quad_centroids_.try_emplace(key, 0);
    if (fresh) *id = add(average(face));
    return *id;
  }
  SmallFace key{};
  key.n = static_cast<uint32_t>(face.size());
  std::copy(face.begin(), face.end(), key.ids.begin());
  std::sort(key.ids.begin(), key.ids.begin() + key.n);
  auto [id, fresh] = face_centroids_.try_emplace(key, 0);
  if (fresh) *id = add(average(face));
  return *id;
}

Vec3 VertexHash::average(const std::vector<uint32_t>& ids) const {
  Vec3 s;
  for (uint32_t v : ids) s += vertices_[v];
  return (1.0 / ids.size()) * s;
}

void VertexHash::release_derived() {
  release(edge_ids_, decltype(edge_ids_){{kNoKey, kNoKey}});
  release(edge_midpoints_, decltype(edge_midpoints_){kNoKey});
  release(quad_centroids_, decltype(quad_centroids_){kNoQuad});
  release(face_centroids_, decltype(face_centroids_){SmallFace{{}, UINT32_MAX}});
  decltype(large_face_centroids_)().swap(large_face_centroids_);
}

void VertexHash::release_lattice() { release(lattice_ids_, decltype(lattice_ids_){kNoKey}); }

}  // namespace hexref
