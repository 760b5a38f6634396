#include "subdivide/lattice.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/error.h"

namespace hexref {

namespace {

// VTK corner order as 0/1 offsets per axis, and back.
constexpr std::array<std::array<int, 3>, 8> kOffset = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
int corner_at(const std::array<int, 3>& o) {
  for (int c = 0; c < 8; ++c)
    if (kOffset[c] == o) return c;
  return -1;
}

// Local entities of a block. Face f = 2 * axis + side, its local axes u = axis + 1, v = axis + 2 (mod 3) and its
// corners q = 0..3 at (u, v) = (0,0), (1,0), (1,1), (0,1). Edge e = 4 * axis + b1 + 2 * b2 runs along `axis` with
// offsets b1, b2 on the axes axis + 1, axis + 2.
int face_corner(int f, int q) {
  const int axis = f / 2;
  std::array<int, 3> o{};
  o[axis] = f % 2;
  o[(axis + 1) % 3] = (q == 1 || q == 2) ? 1 : 0;
  o[(axis + 2) % 3] = (q >= 2) ? 1 : 0;
  return corner_at(o);
}
int edge_corner(int e, int end) {
  const int axis = e / 4;
  std::array<int, 3> o{};
  o[axis] = end;
  o[(axis + 1) % 3] = e % 2;
  o[(axis + 2) % 3] = (e / 2) % 2;
  return corner_at(o);
}

uint32_t coord(const LatticeIndex& p, int axis) { return axis == 0 ? p.i : axis == 1 ? p.j : p.k; }
LatticeIndex from_coords(const std::array<uint32_t, 3>& c) { return {c[0], c[1], c[2]}; }

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }

enum : uint64_t { kVertex = 0, kEdge = 1, kFace = 2, kInterior = 3 };
constexpr int kBits = 15;

}  // namespace

Lattice::Lattice(const Box3& domain, int levels) : domain_(domain), levels_(levels), n_(1u << levels) {
  h_ = {domain.size().x / n_, domain.size().y / n_, domain.size().z / n_};
  block_extent_ = domain.size();
}

Lattice::Lattice(const HexScaffold& scaffold, const Box3& domain, int levels)
    : domain_(domain), levels_(levels), n_(1u << levels), multi_(true), scaffold_(scaffold) {
  if (levels < 1 || levels > kMaxBlockLevels)
    throw Error(ErrorKind::BadOption, "a hex scaffold is split at most " + std::to_string(kMaxBlockLevels) +
                                          " levels per block, not " + std::to_string(levels));
  if (scaffold.hexes.empty() || scaffold.hexes.size() >= kMaxBlocks)
    throw Error(ErrorKind::BadOption, "a hex scaffold needs 1 to " + std::to_string(kMaxBlocks - 1) + " hexes, not " +
                                          std::to_string(scaffold.hexes.size()));
  build_frames();
}

void Lattice::build_frames() {
  const size_t blocks = scaffold_.hexes.size();
  std::map<std::array<uint32_t, 2>, uint32_t> edge_id;
  std::map<std::array<uint32_t, 4>, uint32_t> face_id;
  block_faces_.resize(blocks);
  block_edges_.resize(blocks);
  vertex_uses_.assign(scaffold_.points.size(), {});
  for (uint32_t b = 0; b < blocks; ++b) {
    const Hex& hex = scaffold_.hexes[b];
    Box3 bounds{scaffold_.points[hex[0]], scaffold_.points[hex[0]]};
    for (int c = 0; c < 8; ++c) {
      vertex_uses_[hex[c]].push_back({b, uint8_t(c)});
      const Vec3& x = scaffold_.points[hex[c]];
      for (int a = 0; a < 3; ++a) {
        bounds.lo[a] = std::min(bounds.lo[a], x[a]);
        bounds.hi[a] = std::max(bounds.hi[a], x[a]);
      }
    }
    for (int a = 0; a < 3; ++a) block_extent_[a] = std::max(block_extent_[a], bounds.size()[a]);
    for (int e = 0; e < 12; ++e) {
      const uint32_t u = hex[edge_corner(e, 0)], v = hex[edge_corner(e, 1)];
      const std::array<uint32_t, 2> sorted{std::min(u, v), std::max(u, v)};
      auto [it, fresh] = edge_id.try_emplace(sorted, static_cast<uint32_t>(edge_vertices_.size()));
      if (fresh) {
        edge_vertices_.push_back(sorted);
        edge_uses_.emplace_back();
      }
      block_edges_[b][e] = {it->second, u > v};
      edge_uses_[it->second].push_back({b, uint8_t(e)});
    }
    for (int f = 0; f < 6; ++f) {
      std::array<uint32_t, 4> w;
      for (int q = 0; q < 4; ++q) w[q] = hex[face_corner(f, q)];
      const int origin = static_cast<int>(std::min_element(w.begin(), w.end()) - w.begin());
      const int next = (origin + 1) % 4, prev = (origin + 3) % 4;
      const int s_neighbour = w[next] < w[prev] ? next : prev, t_neighbour = s_neighbour == next ? prev : next;
      // The edge q -> q + 1 runs along u for even q, along v for odd q.
      const bool s_along_u = s_neighbour == next ? origin % 2 == 0 : prev % 2 == 0;
      std::array<uint32_t, 4> sorted = w;
      std::sort(sorted.begin(), sorted.end());
      auto [it, fresh] = face_id.try_emplace(sorted, static_cast<uint32_t>(face_vertices_.size()));
      if (fresh) {
        face_vertices_.push_back({w[origin], w[s_neighbour], w[(origin + 2) % 4], w[t_neighbour]});
        face_uses_.emplace_back();
      }
      block_faces_[b][f] = {it->second, uint8_t(origin), s_along_u};
      face_uses_[it->second].push_back({b, uint8_t(f)});
    }
  }
}

uint64_t Lattice::entity_key(uint32_t block, LatticeIndex p) const {
  int on[3], free_axis = -1, fixed_axis = -1, count = 0;
  for (int a = 0; a < 3; ++a) {
    const uint32_t x = coord(p, a);
    on[a] = x == 0 ? 0 : x == n_ ? 1 : -1;
    if (on[a] >= 0) {
      ++count;
      fixed_axis = a;
    } else {
      free_axis = a;
    }
  }
  if (count == 0)
    return (kInterior << 62) | (uint64_t(block) << (3 * kBits)) | (uint64_t(p.i) << (2 * kBits)) |
           (uint64_t(p.j) << kBits) | uint64_t(p.k);
  if (count == 3) return (kVertex << 62) | scaffold_.hexes[block][corner_at({on[0], on[1], on[2]})];
  if (count == 2) {
    const int e = 4 * free_axis + on[(free_axis + 1) % 3] + 2 * on[(free_axis + 2) % 3];
    const EdgeFrame& frame = block_edges_[block][e];
    const uint32_t t = frame.reversed ? n_ - coord(p, free_axis) : coord(p, free_axis);
    return (kEdge << 62) | (uint64_t(frame.edge) << kBits) | t;
  }
  const int f = 2 * fixed_axis + on[fixed_axis];
  const FaceFrame& frame = block_faces_[block][f];
  const uint32_t x = coord(p, (fixed_axis + 1) % 3), y = coord(p, (fixed_axis + 2) % 3);
  const bool ox = frame.origin == 1 || frame.origin == 2, oy = frame.origin >= 2;
  const uint32_t dx = ox ? n_ - x : x, dy = oy ? n_ - y : y;
  const uint32_t s = frame.s_along_u ? dx : dy, t = frame.s_along_u ? dy : dx;
  return (kFace << 62) | (uint64_t(frame.face) << (2 * kBits)) | (uint64_t(s) << kBits) | t;
}

Vec3 Lattice::entity_point(uint32_t block, LatticeIndex p) const {
  const uint64_t k = entity_key(block, p);
  const uint64_t mask = (uint64_t(1) << kBits) - 1;
  const double inv = 1.0 / n_;
  const std::vector<Vec3>& x = scaffold_.points;
  switch (k >> 62) {
    case kVertex:
      return x[k & ((uint64_t(1) << 62) - 1)];
    case kEdge: {
      const auto& e = edge_vertices_[(k >> kBits) & ((uint64_t(1) << 47) - 1)];
      return lerp(x[e[0]], x[e[1]], (k & mask) * inv);
    }
    case kFace: {
      const auto& f = face_vertices_[(k >> (2 * kBits)) & 0xffffffffu];
      const double s = ((k >> kBits) & mask) * inv, t = (k & mask) * inv;
      return lerp(lerp(x[f[0]], x[f[1]], s), lerp(x[f[3]], x[f[2]], s), t);
    }
    default: {
      const Hex& h = scaffold_.hexes[block];
      const double u = p.i * inv, v = p.j * inv, w = p.k * inv;
      const Vec3 y0 = lerp(lerp(x[h[0]], x[h[1]], u), lerp(x[h[3]], x[h[2]], u), v);
      const Vec3 y1 = lerp(lerp(x[h[4]], x[h[5]], u), lerp(x[h[7]], x[h[6]], u), v);
      return lerp(y0, y1, w);
    }
  }
}

Box3 Lattice::cell_bounds(uint32_t block, LatticeIndex lo, LatticeIndex hi) const {
  if (!multi_) return Box3{cuboid_point(lo), cuboid_point(hi)};
  Box3 box{};
  for (int c = 0; c < 8; ++c) {
    const LatticeIndex q{kOffset[c][0] ? hi.i : lo.i, kOffset[c][1] ? hi.j : lo.j, kOffset[c][2] ? hi.k : lo.k};
    const Vec3 x = entity_point(block, q);
    if (c == 0) box = {x, x};
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = std::min(box.lo[a], x[a]);
      box.hi[a] = std::max(box.hi[a], x[a]);
    }
  }
  return box;
}

void Lattice::representations(uint32_t block, LatticeIndex p, std::vector<BlockPoint>& out) const {
  out.clear();
  out.push_back({block, p});
  if (!multi_) return;
  const uint64_t k = entity_key(block, p);
  const uint64_t mask = (uint64_t(1) << kBits) - 1;
  switch (k >> 62) {
    case kVertex:
      for (const Use& u : vertex_uses_[k & ((uint64_t(1) << 62) - 1)])
        if (u.block != block) {
          const auto& o = kOffset[u.local];
          out.push_back({u.block, {o[0] * n_, o[1] * n_, o[2] * n_}});
        }
      return;
    case kEdge:
      for (const Use& u : edge_uses_[(k >> kBits) & ((uint64_t(1) << 47) - 1)])
        if (u.block != block) {
          const int axis = u.local / 4;
          const uint32_t t = static_cast<uint32_t>(k & mask);
          std::array<uint32_t, 3> c{};
          c[axis] = block_edges_[u.block][u.local].reversed ? n_ - t : t;
          c[(axis + 1) % 3] = (u.local % 2) * n_;
          c[(axis + 2) % 3] = ((u.local / 2) % 2) * n_;
          out.push_back({u.block, from_coords(c)});
        }
      return;
    case kFace:
      for (const Use& u : face_uses_[(k >> (2 * kBits)) & 0xffffffffu])
        if (u.block != block) {
          const FaceFrame& frame = block_faces_[u.block][u.local];
          const uint32_t s = static_cast<uint32_t>((k >> kBits) & mask), t = static_cast<uint32_t>(k & mask);
          const uint32_t dx = frame.s_along_u ? s : t, dy = frame.s_along_u ? t : s;
          const bool ox = frame.origin == 1 || frame.origin == 2, oy = frame.origin >= 2;
          const int axis = u.local / 2;
          std::array<uint32_t, 3> c{};
          c[axis] = (u.local % 2) * n_;
          c[(axis + 1) % 3] = ox ? n_ - dx : dx;
          c[(axis + 2) % 3] = oy ? n_ - dy : dy;
          out.push_back({u.block, from_coords(c)});
        }
      return;
    default:
      return;
  }
}

bool Lattice::on_shared_boundary(uint32_t block, LatticeIndex p) const {
  if (!multi_) return false;
  const uint64_t k = entity_key(block, p);
  switch (k >> 62) {
    case kVertex: return vertex_uses_[k & ((uint64_t(1) << 62) - 1)].size() > 1;
    case kEdge: return edge_uses_[(k >> kBits) & ((uint64_t(1) << 47) - 1)].size() > 1;
    case kFace: return face_uses_[(k >> (2 * kBits)) & 0xffffffffu].size() > 1;
    default: return false;
  }
}

}  // namespace hexref
