#include "levelset/contour.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/hex_mesh.h"
#include "core/progress.h"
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
  Contourer(const ScalarVolume& v, double iso, const ContourOptions& o, ContourStats* stats)
      : v_(v), iso_(iso), pad_(o.pad), layers_(o.pad_layers), method_(o.method), stats_(stats) {
    for (int a = 0; a < 3; ++a) padded_[a] = v.dims[a] + 2 * layers_;
  }

  SurfaceMesh run() {
    Progress progress("contouring", uint64_t(std::max<int64_t>(v_.dims[2] + 2 * layers_ - 1, 0)));
    for (int64_t k = -layers_; k < v_.dims[2] + layers_ - 1; ++k, progress.advance())
      for (int64_t j = -layers_; j < v_.dims[1] + layers_ - 1; ++j)
        for (int64_t i = -layers_; i < v_.dims[0] + layers_ - 1; ++i) {
          if (method_ == ContourMethod::Mc33) cell(i, j, k);
          else tetra_cell(i, j, k);
        }
    return std::move(out_);
  }

 private:
  // Outside the grid: the nearest border sample ramped linearly to pad over `layers_` (Chebyshev distance).
  double sample(int64_t i, int64_t j, int64_t k) const {
    const int64_t ci = std::clamp<int64_t>(i, 0, v_.dims[0] - 1), cj = std::clamp<int64_t>(j, 0, v_.dims[1] - 1),
                  ck = std::clamp<int64_t>(k, 0, v_.dims[2] - 1);
    const int64_t d = std::max({std::abs(i - ci), std::abs(j - cj), std::abs(k - ck)});
    if (d == 0) return v_.at(i, j, k);
    if (d >= layers_) return pad_;
    const double border = v_.at(ci, cj, ck);  // the same ramp for every isovalue: nested surfaces stay nested
    return border + (pad_ - border) * static_cast<double>(d) / static_cast<double>(layers_);
  }
  int64_t padded_index(int64_t i, int64_t j, int64_t k) const {
    return (i + layers_) + padded_[0] * ((j + layers_) + padded_[1] * (k + layers_));
  }

  // A cut point on the grid segment from g0 to g0 + step (step: 0/1 per axis, direction id dir of 7).
  uint32_t cut_point(const int64_t g0[3], const int step[3], int dir) {
    const int64_t key = padded_index(g0[0], g0[1], g0[2]) * 7 + dir;
    auto [it, fresh] = edge_vertex_.try_emplace(key, 0);
    if (!fresh) return it->second;
    const double v0 = sample(g0[0], g0[1], g0[2]), v1 = sample(g0[0] + step[0], g0[1] + step[1], g0[2] + step[2]);
    const double t = (iso_ - v0) / (v1 - v0);
    const double s = kCutMargin + (1 - 2 * kCutMargin) * std::clamp(t, 0.0, 1.0);
    Vec3 p = v_.point(g0[0], g0[1], g0[2]);
    for (int a = 0; a < 3; ++a) p[a] += s * step[a] * v_.spacing[a];
    it->second = static_cast<uint32_t>(out_.vertices.size());
    out_.vertices.push_back(p);
    return it->second;
  }

  // Freudenthal: 6 tetrahedra 0-a-b-6 along the monotone paths from corner 0 to corner 6.
  void tetra_cell(int64_t i, int64_t j, int64_t k) {
    static constexpr int kTets[6][4] = {{0, 1, 2, 6}, {0, 1, 5, 6}, {0, 3, 2, 6}, {0, 3, 7, 6}, {0, 4, 5, 6}, {0, 4, 7, 6}};
    std::array<double, 8> s;
    int mask = 0;
    for (int c = 0; c < 8; ++c) {
      s[c] = sample(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2]);
      mask |= s[c] >= iso_ ? 1 << c : 0;
    }
    if (mask == 0 || mask == 255) return;
    if (stats_) ++stats_->cells_cut;
    const int64_t base[3] = {i, j, k};
    for (const auto& tet : kTets) {
      int in[4], out[4], n_in = 0, n_out = 0;
      for (int q = 0; q < 4; ++q) (s[tet[q]] >= iso_ ? in[n_in++] : out[n_out++]) = tet[q];
      if (n_in == 0 || n_out == 0) continue;
      auto cut = [&](int a, int b) {
        if (kCorner[a][0] + kCorner[a][1] + kCorner[a][2] > kCorner[b][0] + kCorner[b][1] + kCorner[b][2]) std::swap(a, b);
        const int step[3] = {kCorner[b][0] - kCorner[a][0], kCorner[b][1] - kCorner[a][1], kCorner[b][2] - kCorner[a][2]};
        const int64_t g0[3] = {base[0] + kCorner[a][0], base[1] + kCorner[a][1], base[2] + kCorner[a][2]};
        return cut_point(g0, step, step[0] + 2 * step[1] + 4 * step[2] - 1);
      };
      // The polygon separates the inside corners from the outside ones; its normal must point outward.
      Vec3 in_c{0, 0, 0}, out_c{0, 0, 0};
      for (int q = 0; q < n_in; ++q) in_c += corner_point(base, in[q]);
      for (int q = 0; q < n_out; ++q) out_c += corner_point(base, out[q]);
      const Vec3 outward = (1.0 / n_out) * out_c - (1.0 / n_in) * in_c;
      std::vector<uint32_t> poly;
      if (n_in == 1) poly = {cut(in[0], out[0]), cut(in[0], out[1]), cut(in[0], out[2])};
      else if (n_out == 1) poly = {cut(in[0], out[0]), cut(in[1], out[0]), cut(in[2], out[0])};
      else poly = {cut(in[0], out[0]), cut(in[0], out[1]), cut(in[1], out[1]), cut(in[1], out[0])};
      const Vec3 p0 = out_.vertices[poly[0]];
      const Vec3 normal = cross(out_.vertices[poly[1]] - p0, out_.vertices[poly[2]] - p0);
      if (dot(normal, outward) < 0) std::reverse(poly.begin(), poly.end());
      out_.triangles.push_back({poly[0], poly[1], poly[2]});
      if (poly.size() == 4) out_.triangles.push_back({poly[0], poly[2], poly[3]});
    }
  }
  Vec3 corner_point(const int64_t base[3], int c) const {
    return v_.point(base[0] + kCorner[c][0], base[1] + kCorner[c][1], base[2] + kCorner[c][2]);
  }

  uint32_t cut_vertex(const int64_t g0[3], int axis) {
    int step[3] = {0, 0, 0};
    step[axis] = 1;
    return cut_point(g0, step, step[0] + 2 * step[1] + 4 * step[2] - 1);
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
  int64_t layers_;
  ContourMethod method_;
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

SurfaceMesh contour_volume(const ScalarVolume& v, double iso, const ContourOptions& options, ContourStats* stats) {
  if (stats) {
    for (double s : v.values) stats->samples_at_iso += s == iso ? 1 : 0;
  }
  return Contourer(v, iso, options, stats).run();
}

}  // namespace hexref
