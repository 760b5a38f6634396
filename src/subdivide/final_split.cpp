#include "subdivide/final_split.h"

#include <algorithm>
#include <array>
#include <unordered_map>

#include "core/error.h"
#include "exact/predicates.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/mc33_cases.h"
#include "subdivide/midpoint_subdivision.h"

namespace hexref {

namespace {

struct PairHash {
  size_t operator()(const std::pair<uint64_t, uint64_t>& p) const { return p.first * 0x9E3779B97F4A7C15ull ^ p.second; }
};
struct VectorHash {
  size_t operator()(const std::vector<uint32_t>& v) const {
    size_t h = v.size();
    for (uint32_t x : v) h = h * 0x100000001B3ull ^ x;
    return h;
  }
};

bool hex_positive(const std::vector<Vec3>& x, const Hex& h) {
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    if (exact::orient3d(x[h[c]], x[h[n[0]]], x[h[n[1]]], x[h[n[2]]]) != Sign::Positive) return false;
  }
  return true;
}

class MeshAssembler {
 public:
  MeshAssembler(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                const FinalSplitOptions& options, FinalSplitStats& stats)
      : tree_(tree), lattice_(tree.lattice()), surfaces_(surfaces), corners_(corners), options_(options), stats_(stats) {}

  HexMesh run() {
    for (int32_t leaf : tree_.leaves()) split_leaf(tree_.cells()[leaf]);
    find_hanging_nodes();
    return std::move(mesh_);
  }

 private:
  uint32_t lattice_vertex(LatticeIndex p) {
    auto [it, fresh] = lattice_ids_.emplace(Lattice::key(p), 0);
    if (fresh) it->second = add_vertex(lattice_.point(p));
    return it->second;
  }
  bool has_lattice_vertex(LatticeIndex p, uint32_t& id) const {
    auto it = lattice_ids_.find(Lattice::key(p));
    if (it == lattice_ids_.end()) return false;
    id = it->second;
    return true;
  }
  uint32_t add_vertex(const Vec3& p) {
    mesh_.vertices.push_back(p);
    return static_cast<uint32_t>(mesh_.vertices.size() - 1);
  }
  void add_hex(const Hex& h, int region, int level) {
    mesh_.hexes.push_back(h);
    mesh_.region.push_back(region);
    mesh_.level.push_back(level);
  }

  void split_leaf(const Cell& cell) {
    std::array<LatticeIndex, 8> corner;
    std::array<int, 8> region;
    for (int c = 0; c < 8; ++c) {
      corner[c] = tree_.corner(cell, c);
      region[c] = corners_.at(corner[c]).region;
    }
    const bool one_region = std::all_of(region.begin(), region.end(), [&](int r) { return r == region[0]; });
    if (one_region) {
      if (cell.boundary && cell.level == tree_.leaf_level()) ++stats_.hidden_boundary_cells;
      ++stats_.cases["0"];
      plain_split(cell, region[0]);
      return;
    }
    cut_split(cell, corner, region);
  }

  void plain_split(const Cell& cell, int region) {
    const uint32_t h = tree_.size_of(cell) / 2;
    ++stats_.plain_cells;
    for (int octant = 0; octant < 8; ++octant) {
      const LatticeIndex o{cell.origin.i + (octant & 1) * h, cell.origin.j + ((octant >> 1) & 1) * h,
                           cell.origin.k + ((octant >> 2) & 1) * h};
      Hex hex;
      for (int c = 0; c < 8; ++c) {
        static constexpr int off[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        hex[c] = lattice_vertex({o.i + off[c][0] * h, o.j + off[c][1] * h, o.k + off[c][2] * h});
      }
      lattice_boxes_.push_back({o, h});
      add_hex(hex, region, cell.level + 1);
    }
  }

  // The object whose surface separates the two regions present, and which region is its inside.
  int separating_object(const Cell& cell, const std::array<int, 8>& region, int& inner, int& outer) {
    int a = region[0], b = -1;
    for (int r : region)
      if (r != a) {
        if (b >= 0 && r != b) b = -2;
        if (b == -1) b = r;
      }
    if (b >= 0) {
      if (surfaces_.parent_region(a) == b) { inner = a; outer = b; return a - 1; }
      if (surfaces_.parent_region(b) == a) { inner = b; outer = a; return b - 1; }
    }
    ++stats_.multi_surface_cells;
    const Vec3 p = lattice_.point(cell.origin);
    throw Error(ErrorKind::InvariantViolated,
                "two surfaces pass through one cell near (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                    std::to_string(p.z) + "): the objects are closer than the tolerance resolves; use a smaller "
                    "--tolerance or more --levels");
  }

  uint32_t cut_point(int object, LatticeIndex a, LatticeIndex b, double da, double db) {
    uint64_t ka = Lattice::key(a), kb = Lattice::key(b);
    if (ka > kb) { std::swap(ka, kb); std::swap(a, b); std::swap(da, db); }
    auto [it, fresh] = edge_ids_.emplace(std::make_pair(ka, kb), 0);
    if (!fresh) return it->second;
    const Vec3 pa = lattice_.point(a), pb = lattice_.point(b);
    const std::vector<double> t = surfaces_.crossings(object, pa, pb);
    double s = t.empty() ? da / (da + db) : t[t.size() / 2];
    if (!(s == s)) s = 0.5;
    s = std::clamp(s, options_.cut_clamp, 1 - options_.cut_clamp);
    it->second = add_vertex(pa + s * (pb - pa));
    return it->second;
  }

  uint32_t derived_edge_point(uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    auto [it, fresh] = derived_edges_.emplace(std::make_pair(uint64_t(a), uint64_t(b)), 0);
    if (fresh) it->second = add_vertex(0.5 * (mesh_.vertices[a] + mesh_.vertices[b]));
    return it->second;
  }

  uint32_t derived_face_point(const std::vector<uint32_t>& face) {
    std::vector<uint32_t> key = face;
    std::sort(key.begin(), key.end());
    auto [it, fresh] = derived_faces_.emplace(std::move(key), 0);
    if (fresh) it->second = add_vertex(average(face));
    return it->second;
  }

  Vec3 average(const std::vector<uint32_t>& ids) const {
    Vec3 s;
    for (uint32_t v : ids) s += mesh_.vertices[v];
    return (1.0 / ids.size()) * s;
  }

  void cut_split(const Cell& cell, const std::array<LatticeIndex, 8>& corner, const std::array<int, 8>& region) {
    int inner = 0, outer = 0;
    const int object = separating_object(cell, region, inner, outer);
    std::array<bool, 8> inside;
    std::array<double, 8> value;
    for (int c = 0; c < 8; ++c) {
      inside[c] = region[c] == inner;
      value[c] = corners_.at(corner[c]).distance;
    }
    const CellCut cut = cut_boundary_cell(inside, value);
    const Mc33Case mc = classify_mc33(inside, value, cut);
    ++stats_.cases[mc.name];
    if (mc.tunnel) ++stats_.tunnel_suspects;
    ++stats_.cut_cells;

    std::array<uint32_t, 20> local{};
    std::array<bool, 8> corner_is_lattice{};
    for (int c = 0; c < 8; ++c) {
      local[c] = lattice_vertex(corner[c]);
      corner_is_lattice[c] = true;
    }
    for (int e = 0; e < 12; ++e)
      if (cut.edge_cut[e]) {
        const int a = kHexEdges[e][0], b = kHexEdges[e][1];
        local[8 + e] = cut_point(object, corner[a], corner[b], value[a], value[b]);
      }
    for (const CellPiece& piece : cut.pieces) {
      ++stats_.pieces;
      emit_piece(cell, corner, local, piece, piece.inside ? inner : outer);
    }
  }

  void emit_piece(const Cell& cell, const std::array<LatticeIndex, 8>& corner, const std::array<uint32_t, 20>& local,
                  const CellPiece& piece, int region) {
    PolyhedronFaces poly;
    std::vector<uint32_t> all;
    for (const auto& face : piece.faces) {
      std::vector<uint32_t> g;
      for (int v : face) g.push_back(local[v]);
      for (uint32_t v : g) all.push_back(v);
      poly.faces.push_back(std::move(g));
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    // Local corner id of each global lattice corner (for lattice midpoints).
    auto corner_of = [&](uint32_t g) { for (int c = 0; c < 8; ++c) if (local[c] == g) return c; return -1; };
    auto lattice_mid = [&](LatticeIndex a, LatticeIndex b) {
      return LatticeIndex{(a.i + b.i) / 2, (a.j + b.j) / 2, (a.k + b.k) / 2};
    };
    DerivedPoints points;
    points.edge_point = [&](uint32_t a, uint32_t b) {
      const int ca = corner_of(a), cb = corner_of(b);
      if (ca >= 0 && cb >= 0) return lattice_vertex(lattice_mid(corner[ca], corner[cb]));  // an uncut cube edge
      return derived_edge_point(a, b);
    };
    points.face_point = [&](size_t f) {
      const auto& face = piece.faces[f];
      if (piece.face_cube_face[f] >= 0 && face.size() == 4 && std::all_of(face.begin(), face.end(), [](int v) { return v < 8; }))
        return lattice_vertex(lattice_mid(corner[face[0]], corner[face[2]]));  // an uncut cube face
      return derived_face_point(poly.faces[f]);
    };
    const size_t first_vertex = mesh_.vertices.size();
    const size_t first_hex = mesh_.hexes.size();
    points.centre = add_vertex(average(all));
    std::vector<Hex> hexes;
    midpoint_subdivide(poly, points, hexes);
    bool ok = std::all_of(hexes.begin(), hexes.end(), [&](const Hex& h) { return hex_positive(mesh_.vertices, h); });
    if (!ok) {
      ++stats_.centre_retries;
      // The centre enters only the centre corner: try the average of the face centroids, then points pulled
      // towards it from the vertex average.
      Vec3 face_avg;
      for (const Hex& h : hexes) face_avg += mesh_.vertices[h[2]] + mesh_.vertices[h[5]] + mesh_.vertices[h[7]];
      face_avg = (1.0 / (3 * hexes.size())) * face_avg;
      const Vec3 vert_avg = mesh_.vertices[points.centre];
      for (double w : {1.0, 0.5, 0.75, 0.25, 1.5}) {
        mesh_.vertices[points.centre] = vert_avg + w * (face_avg - vert_avg);
        ok = std::all_of(hexes.begin(), hexes.end(), [&](const Hex& h) { return hex_positive(mesh_.vertices, h); });
        if (ok) break;
      }
      if (!ok) ++stats_.inverted_pieces;
    }
    (void)first_vertex;
    (void)first_hex;
    for (const Hex& h : hexes) add_hex(h, region, cell.level + 1);
  }

  // With the 2:1 rule, a vertex in the middle of an edge or face of a lattice element is a hanging node
  // whose constraint is that edge's midpoint or that face's bilinear centre.
  void find_hanging_nodes() {
    std::map<uint32_t, HangingNode> found;
    for (const auto& [o, h] : lattice_boxes_) {
      if (h < 2) continue;
      const uint32_t m = h / 2;
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          // Face corners in a fixed order, then its 4 edge midpoints and centre.
          auto at = [&](uint32_t u, uint32_t v) {
            uint32_t c[3];
            c[axis] = side * h;
            c[(axis + 1) % 3] = u;
            c[(axis + 2) % 3] = v;
            return LatticeIndex{o.i + c[0], o.j + c[1], o.k + c[2]};
          };
          const std::array<LatticeIndex, 4> fc = {at(0, 0), at(h, 0), at(h, h), at(0, h)};
          uint32_t id;
          if (has_lattice_vertex(at(m, m), id))
            found.emplace(id, HangingNode{id, 4, {lattice_vertex(fc[0]), lattice_vertex(fc[1]), lattice_vertex(fc[2]),
                                                  lattice_vertex(fc[3])}});
          for (int e = 0; e < 4; ++e) {
            const LatticeIndex a = fc[e], b = fc[(e + 1) % 4];
            if (has_lattice_vertex({(a.i + b.i) / 2, (a.j + b.j) / 2, (a.k + b.k) / 2}, id))
              found.emplace(id, HangingNode{id, 2, {lattice_vertex(a), lattice_vertex(b), 0, 0}});
          }
        }
    }
    for (auto& [id, node] : found) mesh_.hanging.push_back(node);
  }

  const CellTree& tree_;
  const Lattice& lattice_;
  const SurfaceIndex& surfaces_;
  const CornerField& corners_;
  const FinalSplitOptions& options_;
  FinalSplitStats& stats_;
  HexMesh mesh_;
  std::unordered_map<uint64_t, uint32_t> lattice_ids_;
  std::unordered_map<std::pair<uint64_t, uint64_t>, uint32_t, PairHash> edge_ids_;
  std::unordered_map<std::pair<uint64_t, uint64_t>, uint32_t, PairHash> derived_edges_;
  std::unordered_map<std::vector<uint32_t>, uint32_t, VectorHash> derived_faces_;
  std::vector<std::pair<LatticeIndex, uint32_t>> lattice_boxes_;
};

}  // namespace

HexMesh build_final_mesh(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                         const FinalSplitOptions& options, FinalSplitStats& stats) {
  return MeshAssembler(tree, surfaces, corners, options, stats).run();
}

}  // namespace hexref
