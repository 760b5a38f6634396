#include "subdivide/final_split.h"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

#include "core/cancel.h"
#include "core/error.h"
#include "core/progress.h"
#include "quality/move_gate.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/centre_search.h"
#include "subdivide/corner_snapping.h"
#include "subdivide/face_decisions.h"
#include "subdivide/hanging_nodes.h"
#include "subdivide/mc33_cases.h"
#include "subdivide/midpoint_subdivision.h"
#include "subdivide/thin_part_repair.h"
#include "subdivide/vertex_hash.h"
#include "transition/emission.h"

namespace hexref {

namespace {

class MeshAssembler {
 public:
  MeshAssembler(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                const FinalSplitOptions& options, FinalSplitStats& stats)
      : tree_(tree),
        lattice_(tree.lattice()),
        surfaces_(surfaces),
        corners_(corners),
        options_(options),
        stats_(stats),
        vertices_(tree.lattice(), mesh_.vertices, corners.data.size() * 4),  // about 4 plain-split points per corner
        regions_(tree, corners, options.snap_band),
        thin_repair_(options.thin_edges, surfaces, corners, regions_),
        faces_(tree, surfaces, corners, regions_) {}

  HexMesh run() {
    decide_regions_and_faces();
    Progress progress("final split", tree_.leaves().size());
    for (int32_t leaf : tree_.leaves()) {
      check_cancelled();
      split_leaf(tree_.cells()[leaf]);
      progress.advance();
    }
    if (plain_case_cells_) stats_.cases["0"] += plain_case_cells_;
    // Before the hanging-node search: only the lattice points are looked up from here on.
    vertices_.release_derived();
    faces_.release();
    mesh_.hanging = find_hanging_nodes(lattice_boxes_, vertices_);
    // The mesh leaves without its growth slack (the copies fit in what the lattice maps held).
    vertices_.release_lattice();
    decltype(lattice_boxes_)().swap(lattice_boxes_);
    mesh_.hexes.shrink_to_fit();
    mesh_.region.shrink_to_fit();
    mesh_.level.shrink_to_fit();
    mesh_.vertices.shrink_to_fit();
    mesh_.hanging.shrink_to_fit();
    return std::move(mesh_);
  }

 private:
  // Thin-part snaps, then the face decisions with their bridge snaps; again without the thin snaps that ended on
  // a kept bridge (thin_part_repair.h).
  void decide_regions_and_faces() {
    for (int attempt = 0;; ++attempt) {
      stats_.thin_part_snaps = thin_repair_.snap();
      faces_.decide();
      if (!thin_repair_.retry(attempt, faces_.kept_bridge_corners())) break;
    }
    stats_.snapped_corners = regions_.snaps() - stats_.thin_part_snaps;  // the bridge snaps
    stats_.bridge_flips = faces_.bridge_flips();
    stats_.bridges_kept = faces_.bridges_kept();
  }

  uint32_t lattice_vertex(uint32_t block, LatticeIndex p) { return vertices_.lattice_point(block, p); }
  uint32_t add_vertex(const Vec3& p) { return vertices_.add(p); }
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
      region[c] = regions_.region(lattice_.key(cell.block, corner[c]));
    }
    const bool one_region = std::all_of(region.begin(), region.end(), [&](int r) { return r == region[0]; });
    if (one_region) {
      if (cell.boundary) ++stats_.hidden_boundary_cells;
      ++plain_case_cells_;  // added to stats_.cases["0"] at the end (one map update, not one per cell)
      if (options_.merge_interior && !cell.boundary && neighbours_same_level(cell)) keep_whole(cell, corner, region[0]);
      else if (!transition_split(cell, region[0])) plain_split(cell, region[0]);
      return;
    }
    cut_split(cell, corner, region);
  }

  // S58: every leaf sharing a face or an edge with the cell has its level (outside the domain: nothing).
  bool neighbours_same_level(const Cell& cell) const {
    const int64_t s = tree_.size_of(cell), n = lattice_.n();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int away = std::abs(dx) + std::abs(dy) + std::abs(dz);
          if (away == 0 || away == 3) continue;  // itself, or a vertex neighbour
          // A lattice point inside the neighbour region (strictly inside it along the shared face or edge).
          const int64_t d[3] = {dx, dy, dz}, o[3] = {cell.origin.i, cell.origin.j, cell.origin.k};
          int64_t q[3];
          for (int a = 0; a < 3; ++a) q[a] = d[a] < 0 ? o[a] - 1 : d[a] == 0 ? o[a] + s / 2 : o[a] + s;
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) {
            if (lattice_.multi_block() && !same_level_across_blocks(cell, d)) return false;
            continue;  // outside the domain: nothing
          }
          const Cell& c = tree_.cells()[tree_.locate(cell.block, {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})];
          if (c.level != cell.level) return false;
        }
    return true;
  }

  // Beyond the block: every leaf holding the middle of the shared face or edge (any block's view) has the level.
  bool same_level_across_blocks(const Cell& cell, const int64_t d[3]) const {
    const int64_t s = tree_.size_of(cell), o[3] = {cell.origin.i, cell.origin.j, cell.origin.k};
    uint32_t m[3];
    for (int a = 0; a < 3; ++a) m[a] = static_cast<uint32_t>(d[a] < 0 ? o[a] : d[a] == 0 ? o[a] + s / 2 : o[a] + s);
    std::vector<BlockPoint> views;
    std::vector<int32_t> leaves;
    lattice_.representations(cell.block, {m[0], m[1], m[2]}, views);
    for (const BlockPoint& v : views) {
      tree_.leaves_containing(v.block, v.p, leaves);
      for (int32_t leaf : leaves)
        if (tree_.cells()[leaf].level != cell.level) return false;
    }
    return true;
  }

  void keep_whole(const Cell& cell, const std::array<LatticeIndex, 8>& corner, int region) {
    ++stats_.merged_cells;
    Hex hex;
    for (int c = 0; c < 8; ++c) hex[c] = lattice_vertex(cell.block, corner[c]);
    lattice_boxes_.push_back({cell.block, cell.origin, tree_.size_of(cell)});
    add_hex(hex, region, cell.level);
  }

  // A one-region leaf next to finer leaves: its conforming template (src/transition/), no hanging nodes.
  bool transition_split(const Cell& cell, int region) {
    if (!options_.transitions) return false;
    const transition::TransitionTemplate* placed =
        options_.transitions->at(static_cast<int32_t>(&cell - tree_.cells().data()));
    if (!placed) return false;
    transition::emit_template(*placed, tree_, cell,
                              {[&](LatticeIndex p) { return lattice_vertex(cell.block, p); },
                               [&](const std::array<uint64_t, 3>& q, const Vec3& p) {
                                 if ((q[0] | q[1] | q[2]) >> 21)  // never: 2^17 lattice units is beyond any memory
                                   throw Error(ErrorKind::InvariantViolated, "a template point beyond the face-point keys");
                                 const uint64_t key = q[0] | q[1] << 21 | q[2] << 42;
                                 const auto [it, fresh] = template_face_points_.try_emplace(key, 0);
                                 if (fresh) it->second = add_vertex(p);
                                 return it->second;
                               },
                               [&](const Vec3& p) {
                                 stats_.template_inner_vertices.push_back(add_vertex(p));
                                 return stats_.template_inner_vertices.back();
                               },
                               [&](const Hex& h) { add_hex(h, region, cell.level + 1); }});
    return true;
  }

  void plain_split(const Cell& cell, int region) {
    const uint32_t h = tree_.size_of(cell) / 2;
    ++stats_.plain_cells;
    std::array<uint32_t, 27> point;
    point.fill(UINT32_MAX);
    for (int octant = 0; octant < 8; ++octant) {
      const LatticeIndex o{cell.origin.i + (octant & 1) * h, cell.origin.j + ((octant >> 1) & 1) * h,
                           cell.origin.k + ((octant >> 2) & 1) * h};
      Hex hex;
      for (int c = 0; c < 8; ++c) {
        static constexpr int off[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        // The 27 points of the split, each looked up once; the first use still decides the creation order.
        const int a = (octant & 1) + off[c][0], b = ((octant >> 1) & 1) + off[c][1], d = ((octant >> 2) & 1) + off[c][2];
        uint32_t& id = point[(d * 3 + b) * 3 + a];
        if (id == UINT32_MAX)
          id = lattice_vertex(cell.block, {cell.origin.i + a * h, cell.origin.j + b * h, cell.origin.k + d * h});
        hex[c] = id;
      }
      lattice_boxes_.push_back({cell.block, o, h});
      add_hex(hex, region, cell.level + 1);
    }
  }

  // The point where the surface of `object` crosses the lattice edge a-b: the median crossing (linear in the
  // distances when none is found numerically), clamped to [clamp, 1 - clamp] of the edge; keyed by the edge.
  uint32_t cut_point(int object, uint32_t block, LatticeIndex a, LatticeIndex b, double da, double db) {
    uint64_t ka = lattice_.key(block, a), kb = lattice_.key(block, b);
    if (ka > kb) { std::swap(ka, kb); std::swap(a, b); std::swap(da, db); }
    return vertices_.lattice_edge_point(ka, kb, [&] {
      const Vec3 pa = lattice_.point(block, a), pb = lattice_.point(block, b);
      const std::vector<double> t = surfaces_.crossings(object, pa, pb);
      double s = t.empty() ? da / (da + db) : t[t.size() / 2];
      if (!(s == s)) s = 0.5;
      s = std::clamp(s, options_.cut_clamp, 1 - options_.cut_clamp);
      return pa + s * (pb - pa);
    });
  }

  void cut_split(const Cell& cell, const std::array<LatticeIndex, 8>& corner, const std::array<int, 8>& region) {
    const CutSides sides = separating_sides(surfaces_, region, tree_, cell);
    std::array<bool, 8> inside;
    std::array<double, 8> value;
    std::array<uint64_t, 8> key;
    for (int c = 0; c < 8; ++c) {
      key[c] = lattice_.key(cell.block, corner[c]);
      inside[c] = region[c] == sides.inner;
      value[c] = corners_.at(key[c]).distance;
    }
    const CellCut cut = cut_boundary_cell(inside, value, faces_.joined(key));
    const Mc33Case mc = classify_mc33(inside, value, cut);
    ++stats_.cases[mc.name];
    if (mc.tunnel) ++stats_.tunnel_suspects;
    ++stats_.cut_cells;

    std::array<uint32_t, 20> local{};
    for (int c = 0; c < 8; ++c) local[c] = lattice_vertex(cell.block, corner[c]);
    for (int e = 0; e < 12; ++e)
      if (cut.edge_cut[e]) {
        const int a = kHexEdges[e][0], b = kHexEdges[e][1];
        local[8 + e] = cut_point(sides.object, cell.block, corner[a], corner[b], value[a], value[b]);
      }
    for (const CellPiece& piece : cut.pieces) {
      ++stats_.pieces;
      emit_piece(cell, corner, local, piece, piece.inside ? sides.inner : sides.outer, mc.name);
    }
  }

  void emit_piece(const Cell& cell, const std::array<LatticeIndex, 8>& corner, const std::array<uint32_t, 20>& local,
                  const CellPiece& piece, int region, const std::string& case_name) {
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
      if (ca >= 0 && cb >= 0) return lattice_vertex(cell.block, lattice_mid(corner[ca], corner[cb]));  // an uncut cube edge
      return vertices_.edge_midpoint(a, b);
    };
    points.face_point = [&](size_t f) {
      const auto& face = piece.faces[f];
      if (piece.face_cube_face[f] >= 0 && face.size() == 4 && std::all_of(face.begin(), face.end(), [](int v) { return v < 8; }))
        return lattice_vertex(cell.block, lattice_mid(corner[face[0]], corner[face[2]]));  // an uncut cube face
      return vertices_.face_centroid(poly.faces[f]);
    };
    points.centre = add_vertex(vertices_.average(all));
    std::vector<Hex> hexes;
    midpoint_subdivide(poly, points, hexes);
    // The piece's hexes must be certified valid (the move gate's predicate: det J > 0 inside, not only at the
    // corners); else the centre is searched for, and a piece still not valid is counted (the pipeline raises).
    auto all_valid = [&] {
      return std::all_of(hexes.begin(), hexes.end(), [&](const Hex& h) { return hex_valid(mesh_.vertices, h); });
    };
    if (!all_valid()) {
      ++stats_.centre_retries;
      search_centre(hexes, mesh_.vertices, points.centre);
      if (!all_valid()) {
        ++stats_.inverted_pieces;
        ++stats_.inverted_piece_cases[case_name];
      }
    }
    for (const Hex& h : hexes) add_hex(h, region, cell.level + 1);
  }

  const CellTree& tree_;
  const Lattice& lattice_;
  const SurfaceIndex& surfaces_;
  const CornerField& corners_;
  const FinalSplitOptions& options_;
  FinalSplitStats& stats_;
  HexMesh mesh_;
  VertexHash vertices_;  // creation order of ids is fixed by the call order; the maps only find what was created
  CornerRegions regions_;
  ThinPartRepair thin_repair_;
  FaceDecisions faces_;
  std::vector<LatticeBox> lattice_boxes_;  // the hexes made whole from lattice points (where hanging nodes may sit)
  int64_t plain_case_cells_ = 0;
  std::unordered_map<uint64_t, uint32_t> template_face_points_;  // template points on cell faces, off the lattice
};

}  // namespace

HexMesh build_final_mesh(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                         const FinalSplitOptions& options, FinalSplitStats& stats) {
  try {
    return MeshAssembler(tree, surfaces, corners, options, stats).run();
  } catch (const SurfacesTooClose&) {
    ++stats.multi_surface_cells;
    throw;
  }
}

}  // namespace hexref
