#include "levelset/contour.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/hex_mesh.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/mc33_cases.h"

namespace hexref {

namespace {

constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// The cap loops of the inside pieces (local numbering 8 + edge), which depend only on the corner signs and the
// face decisions: cached per (mask, decisions).
struct CellShape {
  std::vector<std::vector<int>> loops;
  int base = 0;
};

bool may_have_tunnel(int base) { return base == 4 || base == 6 || base == 7 || base == 10 || base == 12 || base == 13; }

class Contourer {
 public:
  Contourer(const ScalarVolume& v, double iso, double pad, ContourStats* stats)
      : v_(v), iso_(iso), pad_(pad), stats_(stats) {
    for (int a = 0; a < 3; ++a) padded_[a] = v.dims[a] + 2;
  }

  SurfaceMesh run() {
    for (int64_t k = -1; k < v_.dims[2]; ++k)
      for (int64_t j = -1; j < v_.dims[1]; ++j)
        for (int64_t i = -1; i < v_.dims[0]; ++i) cell(i, j, k);
    return std::move(out_);
  }

 private:
  double sample(int64_t i, int64_t j, int64_t k) const {
    if (i < 0 || j < 0 || k < 0 || i >= v_.dims[0] || j >= v_.dims[1] || k >= v_.dims[2]) return pad_;
    return v_.at(i, j, k);
  }
  int64_t padded_index(int64_t i, int64_t j, int64_t k) const {
    return (i + 1) + padded_[0] * ((j + 1) + padded_[1] * (k + 1));
  }

  uint32_t cut_vertex(const int64_t g0[3], int axis) {
    const int64_t key = padded_index(g0[0], g0[1], g0[2]) * 3 + axis;
    auto [it, fresh] = edge_vertex_.try_emplace(key, 0);
    if (!fresh) return it->second;
    int64_t g1[3] = {g0[0], g0[1], g0[2]};
    ++g1[axis];
    const double v0 = sample(g0[0], g0[1], g0[2]), v1 = sample(g1[0], g1[1], g1[2]);
    const double t = (iso_ - v0) / (v1 - v0);  // in [0, 1]: exactly one end is >= iso
    const double s = kCutMargin + (1 - 2 * kCutMargin) * std::clamp(t, 0.0, 1.0);
    Vec3 p = v_.point(g0[0], g0[1], g0[2]);
    p[axis] += s * v_.spacing[axis];
    it->second = static_cast<uint32_t>(out_.vertices.size());
    out_.vertices.push_back(p);
    return it->second;
  }

  const CellShape& shape(const std::array<bool, 8>& inside, const std::array<int8_t, 6>& decided, int mask) {
    uint32_t key = static_cast<uint32_t>(mask);
    uint32_t mult = 256;
    for (int f = 0; f < 6; ++f, mult *= 3) key += mult * static_cast<uint32_t>(decided[f] + 1);
    auto [it, fresh] = shapes_.try_emplace(key);
    if (fresh) {
      const CellCut cut = cut_boundary_cell(inside, std::array<double, 8>{}, decided);
      for (const CellPiece& piece : cut.pieces) {
        if (!piece.inside) continue;
        for (size_t f = 0; f < piece.faces.size(); ++f)
          if (piece.face_cube_face[f] < 0) it->second.loops.push_back(piece.faces[f]);
      }
      it->second.base = mc33_base_case(inside);
    }
    return it->second;
  }

  void cell(int64_t i, int64_t j, int64_t k) {
    std::array<bool, 8> inside;
    std::array<double, 8> value;
    int mask = 0;
    for (int c = 0; c < 8; ++c) {
      const double s = sample(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2]);
      inside[c] = s >= iso_;
      value[c] = s - iso_;
      mask |= inside[c] ? 1 << c : 0;
    }
    if (mask == 0 || mask == 255) return;
    const std::array<int8_t, 6> decided = decide_faces(inside, value);
    const CellShape& sh = shape(inside, decided, mask);
    if (stats_) {
      ++stats_->cells_cut;
      ++stats_->base_cases[sh.base];
      for (int8_t d : decided) stats_->ambiguous_faces += d >= 0 ? 1 : 0;
      if (may_have_tunnel(sh.base) && classify_mc33(inside, value, cut_boundary_cell(inside, value, decided)).tunnel)
        ++stats_->tunnel_cells;
    }
    std::array<uint32_t, 12> id{};
    for (int e = 0; e < 12; ++e) {
      const int a = kHexEdges[e][0], b = kHexEdges[e][1];
      if (inside[a] == inside[b]) continue;
      auto sum = [](int c) { return kCorner[c][0] + kCorner[c][1] + kCorner[c][2]; };
      const int lo = sum(a) < sum(b) ? a : b;  // the edge's end with the smaller grid index
      int axis = 0;
      while (kCorner[a][axis] == kCorner[b][axis]) ++axis;
      const int64_t g0[3] = {i + kCorner[lo][0], j + kCorner[lo][1], k + kCorner[lo][2]};
      id[e] = cut_vertex(g0, axis);
    }
    for (const auto& loop : sh.loops) emit(loop, id);
  }

  void emit(const std::vector<int>& loop, const std::array<uint32_t, 12>& id) {
    const size_t n = loop.size();
    auto g = [&](size_t q) { return id[loop[q % n] - 8]; };
    if (n == 3) {
      out_.triangles.push_back({g(0), g(1), g(2)});
    } else if (n == 4) {
      const Vec3 d02 = out_.vertices[g(0)] - out_.vertices[g(2)], d13 = out_.vertices[g(1)] - out_.vertices[g(3)];
      if (dot(d02, d02) <= dot(d13, d13)) {
        out_.triangles.push_back({g(0), g(1), g(2)});
        out_.triangles.push_back({g(0), g(2), g(3)});
      } else {
        out_.triangles.push_back({g(1), g(2), g(3)});
        out_.triangles.push_back({g(1), g(3), g(0)});
      }
    } else {
      Vec3 c{0, 0, 0};
      for (size_t q = 0; q < n; ++q) c += out_.vertices[g(q)];
      c = (1.0 / static_cast<double>(n)) * c;
      const uint32_t ci = static_cast<uint32_t>(out_.vertices.size());
      out_.vertices.push_back(c);
      if (stats_) ++stats_->centroid_vertices;
      for (size_t q = 0; q < n; ++q) out_.triangles.push_back({ci, g(q), g(q + 1)});
    }
  }

  const ScalarVolume& v_;
  double iso_, pad_;
  ContourStats* stats_;
  int64_t padded_[3];
  SurfaceMesh out_;
  std::unordered_map<int64_t, uint32_t> edge_vertex_;
  std::unordered_map<uint32_t, CellShape> shapes_;
};

}  // namespace

double default_pad_value(const ScalarVolume& v, double lowest_iso) {
  double lo = lowest_iso;
  for (double s : v.values) lo = std::min(lo, s);
  if (lo < lowest_iso) return lo;
  return lowest_iso - std::max(1.0, std::fabs(lowest_iso));
}

SurfaceMesh contour_volume(const ScalarVolume& v, double iso, double pad, ContourStats* stats) {
  if (stats) {
    for (double s : v.values) stats->samples_at_iso += s == iso ? 1 : 0;
  }
  return Contourer(v, iso, pad, stats).run();
}

}  // namespace hexref
