#include "subdivide/final_split.h"
#include "core/cancel.h"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/flat_map.h"
#include "core/progress.h"
#include "quality/move_gate.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/centre_search.h"
#include "subdivide/mc33_cases.h"
#include "subdivide/midpoint_subdivision.h"
#include "transition/emission.h"

namespace hexref {

namespace {

using Key2 = std::pair<uint64_t, uint64_t>;
constexpr uint64_t kNoKey = ~uint64_t(0);  // lattice keys use 63 bits and vertex ids are < 2^32 - 1: never a key
struct VectorHash {
  size_t operator()(const std::vector<uint32_t>& v) const {
    size_t h = v.size();
    for (uint32_t x : v) h = h * 0x100000001B3ull ^ x;
    return h;
  }
};

// A derived face's sorted vertex ids, inline (faces of cut pieces have few vertices).
struct SmallFace {
  static constexpr size_t kMax = 10;
  std::array<uint32_t, kMax> ids;
  uint32_t n;
  bool operator==(const SmallFace& o) const {
    if (n != o.n) return false;
    return n > kMax || std::equal(ids.begin(), ids.begin() + n, o.ids.begin());  // n > kMax: the empty mark
  }
};
struct SmallFaceHash {
  size_t operator()(const SmallFace& f) const {
    uint64_t h = f.n;
    for (uint32_t i = 0; i < f.n && i < SmallFace::kMax; ++i) h = mix64(h ^ f.ids[i]);
    return h;
  }
};

// A derived face of at most 4 ids, sorted, padded with UINT32_MAX (a face has >= 3 ids: never all padding).
using Quad4 = std::array<uint32_t, 4>;
const Quad4 kNoQuad = {UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX};
struct Quad4Hash {
  size_t operator()(const Quad4& q) const {
    return mix64((uint64_t(q[0]) << 32 | q[1]) ^ mix64(uint64_t(q[2]) << 32 | q[3]));
  }
};

class MeshAssembler {
 public:
  MeshAssembler(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                const FinalSplitOptions& options, FinalSplitStats& stats)
      : tree_(tree), lattice_(tree.lattice()), surfaces_(surfaces), corners_(corners), options_(options), stats_(stats) {
    lattice_ids_.reserve(corners.data.size() * 4);  // about 4 plain-split points per classified corner
  }

  HexMesh run() {
    for (int attempt = 0;; ++attempt) {
      snap_thin_parts();
      decide_ambiguous_faces();
      if (!retry_thin_snaps(attempt)) break;
    }
    Progress progress("final split", tree_.leaves().size());
    for (int32_t leaf : tree_.leaves()) {
      check_cancelled();
      split_leaf(tree_.cells()[leaf]);
      progress.advance();
    }
    if (plain_case_cells_) stats_.cases["0"] += plain_case_cells_;
    release_split_maps();  // before the hanging-node search: only the lattice ids are read from here on
    find_hanging_nodes();
    // The mesh leaves without its growth slack (the copies fit in what the lattice maps held).
    release(lattice_ids_, decltype(lattice_ids_){kNoKey});
    decltype(lattice_boxes_)().swap(lattice_boxes_);
    mesh_.hexes.shrink_to_fit();
    mesh_.region.shrink_to_fit();
    mesh_.level.shrink_to_fit();
    mesh_.vertices.shrink_to_fit();
    mesh_.hanging.shrink_to_fit();
    return std::move(mesh_);
  }

 private:
  uint32_t lattice_vertex(uint32_t block, LatticeIndex p) {
    auto [id, fresh] = lattice_ids_.try_emplace(lattice_.key(block, p), 0);
    if (fresh) *id = add_vertex(lattice_.point(block, p));
    return *id;
  }
  bool has_lattice_vertex(uint32_t block, LatticeIndex p, uint32_t& id) const {
    const uint32_t* found = lattice_ids_.find(lattice_.key(block, p));
    if (!found) return false;
    id = *found;
    return true;
  }
  template <class Map>
  static void release(Map& map, Map empty) { std::swap(map, empty); }
  void release_split_maps() {
    release(edge_ids_, decltype(edge_ids_){{kNoKey, kNoKey}});
    release(derived_edges_, decltype(derived_edges_){kNoKey});
    release(derived_quads_, decltype(derived_quads_){kNoQuad});
    release(derived_faces_, decltype(derived_faces_){SmallFace{{}, UINT32_MAX}});
    release(face_decision_, decltype(face_decision_){{kNoKey, kNoKey}});
    decltype(derived_faces_large_)().swap(derived_faces_large_);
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
      region[c] = region_at(lattice_.key(cell.block, corner[c]));
    }
    const bool one_region = std::all_of(region.begin(), region.end(), [&](int r) { return r == region[0]; });
    if (one_region) {
      if (cell.boundary && cell.level == tree_.leaf_level()) ++stats_.hidden_boundary_cells;
      ++plain_case_cells_;  // added to stats_.cases["0"] at the end (one map update, not one per cell)
      if (options_.merge_interior && !cell.boundary && neighbours_same_level(cell)) keep_whole(cell, corner, region[0]);
      else if (!transition_split(cell, region[0])) plain_split(cell, region[0]);
      return;
    }
    cut_split(cell, corner, region);
  }

  // The region of a leaf corner: its exact region, unless snapped across the surface (see snap_corner).
  int region_at(uint64_t key) const {
    if (snapped_.size() == 0) return corners_.at(key).region;
    const int32_t* s = snapped_.find(key);
    return s ? *s : corners_.at(key).region;
  }
  int region_at(const BlockPoint& p) const { return region_at(lattice_.key(p.block, p.p)); }

  // A BOUNDARY corner (within the band of the surface) may lie on either side (S38: B vertices can carry either
  // sign). Snapping one corner of a face that would make a bridge in both its cells removes the ambiguity.
  // Only corners whose every cell is a leaf at the leaf level are snapped, so that no coarse cell ever
  // becomes a cut cell and every new cut face has a neighbour of the same level. On a hex scaffold, a corner on a
  // boundary shared by blocks has its cells in several blocks: they are checked through every block's view of it,
  // and only the Any rule applies there (the Simple and JoinsOnce tests read one block's 3x3x3 lattice box). A
  // bridge such a corner could not remove was kept, and its piece inverted (measured: every inverted piece of
  // the shared models' scaffold meshes, 1 and 2, came with as many kept bridges).
  enum class SnapRule { Any, Simple, JoinsOnce };
  bool snap_corner(const BlockPoint& bp, int inner, int outer, SnapRule rule) {
    const LatticeIndex p = bp.p;
    const uint64_t key = lattice_.key(bp.block, p);
    const CornerData& d = corners_.at(key);
    if (!(d.distance <= options_.snap_band) || snapped_.find(key) != nullptr) return false;  // once per corner
    if (lattice_.on_shared_boundary(bp.block, p)) {
      if (rule != SnapRule::Any) return false;
      std::vector<BlockPoint> views;
      lattice_.representations(bp.block, p, views);
      for (const BlockPoint& v : views)
        if (!cells_around_may_snap(v, inner, outer)) return false;
    } else if (!cells_around_may_snap(bp, inner, outer)) {
      return false;
    }
    const int now = region_at(key);
    if (now != inner && now != outer) return false;
    if (rule == SnapRule::Simple && !simple_point(bp, now)) return false;
    if (rule == SnapRule::JoinsOnce && !joins_once(bp, now == inner ? outer : inner)) return false;
    snapped_[key] = now == inner ? outer : inner;
    ++stats_.snapped_corners;
    return true;
  }

  // The cells of bp's block around the corner (those outside the block are another view's) are leaves at the leaf
  // level whose corners all lie in `inner` or `outer`: a snap keeps them two-region cells of the same surface.
  bool cells_around_may_snap(const BlockPoint& bp, int inner, int outer) const {
    const LatticeIndex p = bp.p;
    const uint32_t n = lattice_.n();
    for (int o = 0; o < 8; ++o) {
      const int64_t qi = int64_t(p.i) - ((o & 1) ? 0 : 1), qj = int64_t(p.j) - ((o & 2) ? 0 : 1),
                    qk = int64_t(p.k) - ((o & 4) ? 0 : 1);
      if (qi < 0 || qj < 0 || qk < 0 || qi >= n || qj >= n || qk >= n) continue;
      const Cell& c = tree_.cells()[tree_.locate(bp.block, {uint32_t(qi), uint32_t(qj), uint32_t(qk)})];
      if (c.level != tree_.leaf_level()) return false;
      for (int k = 0; k < 8; ++k) {
        const int r = region_at(tree_.corner_key(c, k));
        if (r != inner && r != outer) return false;
      }
    }
    return true;
  }

  // Thin-part repair: the corners of a thin edge lie in one region and the surface crosses the edge into a part
  // narrower than the cell and back (a wall of the object or a gap outside it). Snapping one corner within the band
  // into that part makes the part appear, one cell thick, instead of a hole (or a bridge) in the interface.
  // A snap may only extend one piece of the target side: among p's 26 neighbours the target side is one
  // 26-component (T26 = 1: no two parts the input may keep apart are joined) that p touches through a face
  // (T6 >= 1: no island made). It may join 6-components of it, which is how a missed wall sampled only at
  // diagonal corners is closed. Corners of thin edges whose neighbours are not yet in the part become eligible
  // when the part grows towards them: repeated until nothing changes.
  void snap_thin_parts() {
    if (!options_.thin_edges) return;
    const int64_t before = stats_.snapped_corners;
    for (bool changed = true; changed;) {
      changed = false;
      for (const ThinEdge& e : *options_.thin_edges) {
        if (region_at(e.a) != region_at(e.b)) continue;  // a corner is in the part already
        const int inner = e.object + 1, outer = surfaces_.parent_region(inner);
        auto snap = [&](const BlockPoint& p) {
          const uint64_t key = lattice_.key(p.block, p.p);
          if (thin_forbidden_.find(key)) return false;
          if (!snap_corner(p, inner, outer, SnapRule::JoinsOnce)) return false;
          thin_snapped_.try_emplace(key, 1);
          return true;
        };
        const bool a_first = corners_.at(lattice_.key(e.a.block, e.a.p)).distance <=
                             corners_.at(lattice_.key(e.b.block, e.b.p)).distance;
        changed |= snap(a_first ? e.a : e.b) || snap(a_first ? e.b : e.a);
      }
    }
    stats_.thin_part_snaps = stats_.snapped_corners - before;
    stats_.snapped_corners = before;  // snapped_corners counts the bridge snaps
  }

  // A thin-part snap that leaves a bridge no flip or bridge snap removes (its piece may invert) is not made: the
  // thin snaps start again without the corners of the kept bridges' faces, a few times at most.
  bool retry_thin_snaps(int attempt) {
    constexpr int kAttempts = 4;
    if (!options_.thin_edges || attempt + 1 >= kAttempts) return false;
    bool forbidden = false;
    for (uint64_t k : kept_bridge_corners_)
      if (thin_snapped_.find(k) && thin_forbidden_.try_emplace(k, 1).second) forbidden = true;
    if (!forbidden) return false;
    release(snapped_, decltype(snapped_){kNoKey});
    release(thin_snapped_, decltype(thin_snapped_){kNoKey});
    stats_.snapped_corners = 0;
    return true;
  }

  // The 3x3x3 block of leaf corners around p (index (dx+1) + 3 (dy+1) + 9 (dz+1)) that lie in `region`; a point
  // outside the domain counts as not in it.
  std::array<bool, 27> block_in(const BlockPoint& bp, int region) const {
    const LatticeIndex p = bp.p;
    const int64_t s = int64_t(1) << (lattice_.levels() - tree_.leaf_level());
    std::array<bool, 27> in{};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int64_t q[3] = {p.i + dx * s, p.j + dy * s, p.k + dz * s};
          const int id = (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] > lattice_.n() || q[1] > lattice_.n() || q[2] > lattice_.n())
            continue;  // outside the domain: the exterior side
          in[id] = region_at(lattice_.key(bp.block, {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])})) == region;
        }
    return in;
  }

  // p joins one 26-component of `target` around it and touches it through a face: T26 = 1, T6 >= 1.
  bool joins_once(const BlockPoint& p, int target) const {
    const std::array<bool, 27> in = block_in(p, target);
    return components_around(in, false, false) == 1 && components_around(in18(in), true, true) >= 1;
  }

  // Digital topology (Bertrand & Malandain): moving p out of its region keeps the topology of both sides iff p
  // is a simple point. The cut cells' face decisions follow neither fixed adjacency pair, so p must be simple for
  // (26, 6) and for (6, 26), judged on its 26 neighbours one leaf cell away (all leaf corners: checked by the
  // caller). Without this test a snap could close a torus's hole (found by a property campaign).
  bool simple_point(const BlockPoint& p, int region) const {
    const std::array<bool, 27> in = block_in(p, region);
    std::array<bool, 27> out;
    for (int i = 0; i < 27; ++i) out[i] = !in[i];
    return simple_26_6(in) && simple_26_6(out);
  }

  static int block_offset(int id, int axis) { return (axis == 0 ? id % 3 : axis == 1 ? (id / 3) % 3 : id / 9) - 1; }

  // x restricted to the 18-neighbourhood (no corner of the block).
  static std::array<bool, 27> in18(const std::array<bool, 27>& x) {
    std::array<bool, 27> y;
    for (int i = 0; i < 27; ++i) {
      int nonzero = 0;
      for (int axis = 0; axis < 3; ++axis) nonzero += block_offset(i, axis) != 0;
      y[i] = x[i] && nonzero <= 2;
    }
    return y;
  }

  // Components of `member` in the block without its centre, 6- or 26-adjacent; with must_touch_centre, only
  // those with a point 6-adjacent to the centre count.
  static int components_around(const std::array<bool, 27>& member, bool six, bool must_touch_centre) {
    auto adjacent = [&](int a, int b, bool six_adjacency) {
      int d = 0, m = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const int e = std::abs(block_offset(a, axis) - block_offset(b, axis));
        if (e > 1) return false;
        d += e;
        m = std::max(m, e);
      }
      return six_adjacency ? d == 1 : m == 1;
    };
    std::array<int, 27> label;
    label.fill(-1);
    int count = 0;
    for (int start = 0; start < 27; ++start) {
      if (start == 13 || !member[start] || label[start] >= 0) continue;
      std::vector<int> stack{start};
      label[start] = count;
      bool touches = false;
      while (!stack.empty()) {
        const int a = stack.back();
        stack.pop_back();
        touches |= adjacent(a, 13, true);
        for (int b = 0; b < 27; ++b)
          if (b != 13 && member[b] && label[b] < 0 && adjacent(a, b, six)) {
            label[b] = count;
            stack.push_back(b);
          }
      }
      if (!must_touch_centre || touches) ++count;
    }
    return count;
  }

  // T26(p, X) = 1 and T6(p, complement) = 1 in the 3x3x3 block around p (the centre excluded).
  static bool simple_26_6(const std::array<bool, 27>& x) {
    std::array<bool, 27> background;
    for (int i = 0; i < 27; ++i) background[i] = !x[i];
    return components_around(x, false, false) == 1 && components_around(in18(background), true, true) == 1;
  }

  // A face of a leaf, keyed by its smallest corner key and the key of the corner opposite it: the same from both
  // cells, also across blocks (two distinct leaf faces never share a diagonal).
  static Key2 face_key(const std::array<uint64_t, 8>& key, int f) {
    int lo = 0;
    for (int i = 1; i < 4; ++i)
      if (key[kHexFaces[f][i]] < key[kHexFaces[f][lo]]) lo = i;
    return {key[kHexFaces[f][lo]], key[kHexFaces[f][(lo + 2) % 4]]};
  }
  std::array<uint64_t, 8> corner_keys(uint32_t block, const std::array<LatticeIndex, 8>& corner) const {
    std::array<uint64_t, 8> key;
    for (int c = 0; c < 8; ++c) key[c] = lattice_.key(block, corner[c]);
    return key;
  }

  struct CutCellInfo {
    int inner = 0, outer = 0;
    uint32_t block = 0;
    std::array<LatticeIndex, 8> corner;
    std::array<uint64_t, 8> key;
    std::array<bool, 8> inside;
    std::array<double, 8> value;
  };

  bool cut_cell_info(const Cell& cell, CutCellInfo& info) {
    std::array<int, 8> region;
    info.block = cell.block;
    for (int c = 0; c < 8; ++c) {
      info.corner[c] = tree_.corner(cell, c);
      info.key[c] = lattice_.key(cell.block, info.corner[c]);
      region[c] = region_at(info.key[c]);
    }
    if (std::all_of(region.begin(), region.end(), [&](int r) { return r == region[0]; })) return false;
    separating_object(cell, region, info.inner, info.outer);
    for (int c = 0; c < 8; ++c) {
      info.inside[c] = region[c] == info.inner;
      info.value[c] = corners_.at(info.key[c]).distance;
    }
    return true;
  }

  // Face decisions are global: the asymptotic decider's choice, flipped on a face whose joined region makes a
  // bridge piece in one of its cells unless the flip makes a bridge in the other (boundary_cell.h).
  void decide_ambiguous_faces() {
    constexpr int kRounds = 32;  // snapping one corner can make a new bridge next to it; bounded
    for (int round = 0; round < kRounds; ++round)
      if (!decide_faces_once(round + 1 < kRounds)) break;
  }

  // One round: decider, bridge flips; with `snap`, snap a corner of each face whose bridge no flip avoids and
  // return true to ask for another round.
  bool decide_faces_once(bool snap) {
    face_decision_.clear();
    stats_.bridge_flips = 0;
    stats_.bridges_kept = 0;
    kept_bridge_corners_.clear();
    std::vector<CutCellInfo> cells;
    // The (cell, face) users of each face key in insertion order: a list threaded through `uses`.
    struct Use {
      int cell, face;
      uint32_t next;
    };
    std::vector<Use> uses;
    FlatMap<Key2, std::pair<uint32_t, uint32_t>, HashPair64> users({kNoKey, kNoKey});  // key -> (first, last) use
    auto add_user = [&](const Key2& key, int cell, int face) {
      const uint32_t u = static_cast<uint32_t>(uses.size());
      uses.push_back({cell, face, UINT32_MAX});
      auto [list, fresh] = users.try_emplace(key, {u, u});
      if (!fresh) {
        uses[list->second].next = u;
        list->second = u;
      }
    };
    for (int32_t leaf : tree_.leaves()) {
      CutCellInfo info;
      if (!cut_cell_info(tree_.cells()[leaf], info)) continue;
      const std::array<int8_t, 6> d = decide_faces(info.inside, info.value);
      for (int f = 0; f < 6; ++f) {
        if (d[f] < 0) continue;
        const auto key = face_key(info.key, f);
        face_decision_.try_emplace(key, d[f]);
        add_user(key, static_cast<int>(cells.size()), f);
      }
      cells.push_back(info);
    }
    auto decisions_of = [&](const CutCellInfo& c) {
      std::array<int8_t, 6> d;
      for (int f = 0; f < 6; ++f) {
        const int8_t* found = face_decision_.find(face_key(c.key, f));
        d[f] = found ? *found : int8_t(-1);
      }
      return d;
    };
    for (int pass = 0; pass < 8; ++pass) {
      bool changed = false;
      for (size_t i = 0; i < cells.size(); ++i) {
        const std::array<int8_t, 6> d = decisions_of(cells[i]);
        for (int f = 0; f < 6; ++f) {
          if (!face_makes_bridge(cells[i].inside, d, f)) continue;
          const auto key = face_key(cells[i].key, f);
          const int8_t flipped = d[f] == 1 ? 0 : 1;
          bool allowed = true;
          for (uint32_t u = users.find(key)->first; u != UINT32_MAX; u = uses[u].next) {
            const int j = uses[u].cell, g = uses[u].face;
            if (j == static_cast<int>(i)) continue;
            std::array<int8_t, 6> e = decisions_of(cells[j]);
            e[g] = flipped;
            allowed &= !face_makes_bridge(cells[j].inside, e, g);
          }
          if (!allowed) continue;
          face_decision_[key] = flipped;
          ++stats_.bridge_flips;
          changed = true;
          break;  // this cell's decisions changed: re-read them on the next pass
        }
      }
      if (!changed) break;
    }
    bool snapped = false;
    for (const CutCellInfo& c : cells) {
      const std::array<int8_t, 6> d = decisions_of(c);
      for (int f = 0; f < 6; ++f) {
        if (!face_makes_bridge(c.inside, d, f)) continue;
        ++stats_.bridges_kept;
        for (int i = 0; i < 4; ++i) kept_bridge_corners_.push_back(c.key[kHexFaces[f][i]]);
        if (!snap) continue;
        // Snap the face corner nearest to the surface that may be snapped.
        std::array<int, 4> order;
        for (int i = 0; i < 4; ++i) order[i] = kHexFaces[f][i];
        std::sort(order.begin(), order.end(), [&](int a, int b) {
          const double da = corners_.at(c.key[a]).distance, db = corners_.at(c.key[b]).distance;
          return da != db ? da < db : a < b;
        });
        // A topology-preserving (simple) corner first; only when none is, any: an inverted hex is worse than a
        // changed interface, which I-IFACE reports.
        for (const SnapRule rule : {SnapRule::Simple, SnapRule::Any}) {
          for (int k : order)
            if (snap_corner({c.block, c.corner[k]}, c.inner, c.outer, rule)) {
              snapped = true;
              break;
            }
          if (snapped) break;
        }
      }
    }
    return snapped;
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
    const transition::PlacedTemplate* placed = options_.transitions->at(static_cast<int32_t>(&cell - tree_.cells().data()));
    if (!placed) return false;
    transition::emit_template(*placed, tree_, cell,
                              {[&](LatticeIndex p) { return lattice_vertex(cell.block, p); },
                               [&](const Vec3& p) { return add_vertex(p); },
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
    const Vec3 p = tree_.corner_point(cell, 0);
    throw SurfacesTooClose(ErrorKind::InvariantViolated,
                "two surfaces pass through one cell near (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                    std::to_string(p.z) + "): the objects are closer than the tolerance resolves; use a smaller "
                    "--tolerance or more --levels");
  }

  uint32_t cut_point(int object, uint32_t block, LatticeIndex a, LatticeIndex b, double da, double db) {
    uint64_t ka = lattice_.key(block, a), kb = lattice_.key(block, b);
    if (ka > kb) { std::swap(ka, kb); std::swap(a, b); std::swap(da, db); }
    auto [id, fresh] = edge_ids_.try_emplace({ka, kb}, 0);
    if (!fresh) return *id;
    const Vec3 pa = lattice_.point(block, a), pb = lattice_.point(block, b);
    const std::vector<double> t = surfaces_.crossings(object, pa, pb);
    double s = t.empty() ? da / (da + db) : t[t.size() / 2];
    if (!(s == s)) s = 0.5;
    s = std::clamp(s, options_.cut_clamp, 1 - options_.cut_clamp);
    const uint32_t v = add_vertex(pa + s * (pb - pa));
    *edge_ids_.find({ka, kb}) = v;  // (crossings() does not touch the map; re-find for clarity)
    return v;
  }

  uint32_t derived_edge_point(uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    auto [id, fresh] = derived_edges_.try_emplace((uint64_t(a) << 32) | b, 0);
    if (fresh) *id = add_vertex(0.5 * (mesh_.vertices[a] + mesh_.vertices[b]));
    return *id;
  }

  uint32_t derived_face_point(const std::vector<uint32_t>& face) {
    if (face.size() > SmallFace::kMax) {  // never seen in practice; kept general
      std::vector<uint32_t> key = face;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = derived_faces_large_.emplace(std::move(key), 0);
      if (fresh) it->second = add_vertex(average(face));
      return it->second;
    }
    if (!face.empty() && face.size() <= 4) {  // most derived faces: a 16-byte key (padded with UINT32_MAX, never an id)
      Quad4 key;
      key.fill(UINT32_MAX);
      std::copy(face.begin(), face.end(), key.begin());
      std::sort(key.begin(), key.begin() + face.size());
      auto [id, fresh] = derived_quads_.try_emplace(key, 0);
      if (fresh) *id = add_vertex(average(face));
      return *id;
    }
    SmallFace key{};
    key.n = static_cast<uint32_t>(face.size());
    std::copy(face.begin(), face.end(), key.ids.begin());
    std::sort(key.ids.begin(), key.ids.begin() + key.n);
    auto [id, fresh] = derived_faces_.try_emplace(key, 0);
    if (fresh) *id = add_vertex(average(face));
    return *id;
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
    const std::array<uint64_t, 8> key = corner_keys(cell.block, corner);
    for (int c = 0; c < 8; ++c) {
      inside[c] = region[c] == inner;
      value[c] = corners_.at(key[c]).distance;
    }
    std::array<int8_t, 6> joined;
    for (int f = 0; f < 6; ++f) {
      const int8_t* found = face_decision_.find(face_key(key, f));
      joined[f] = found ? *found : int8_t(-1);
    }
    const CellCut cut = cut_boundary_cell(inside, value, joined);
    const Mc33Case mc = classify_mc33(inside, value, cut);
    ++stats_.cases[mc.name];
    if (mc.tunnel) ++stats_.tunnel_suspects;
    ++stats_.cut_cells;

    std::array<uint32_t, 20> local{};
    std::array<bool, 8> corner_is_lattice{};
    for (int c = 0; c < 8; ++c) {
      local[c] = lattice_vertex(cell.block, corner[c]);
      corner_is_lattice[c] = true;
    }
    for (int e = 0; e < 12; ++e)
      if (cut.edge_cut[e]) {
        const int a = kHexEdges[e][0], b = kHexEdges[e][1];
        local[8 + e] = cut_point(object, cell.block, corner[a], corner[b], value[a], value[b]);
      }
    for (const CellPiece& piece : cut.pieces) {
      ++stats_.pieces;
      emit_piece(cell, corner, local, piece, piece.inside ? inner : outer, mc.name);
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
      return derived_edge_point(a, b);
    };
    points.face_point = [&](size_t f) {
      const auto& face = piece.faces[f];
      if (piece.face_cube_face[f] >= 0 && face.size() == 4 && std::all_of(face.begin(), face.end(), [](int v) { return v < 8; }))
        return lattice_vertex(cell.block, lattice_mid(corner[face[0]], corner[face[2]]));  // an uncut cube face
      return derived_face_point(poly.faces[f]);
    };
    points.centre = add_vertex(average(all));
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

  // With the 2:1 rule, a vertex in the middle of an edge or face of a lattice element is a hanging node
  // whose constraint is that edge's midpoint or that face's bilinear centre.
  void find_hanging_nodes() {
    std::vector<HangingNode> found;  // then sorted by vertex, keeping the first found per vertex
    for (const auto& box : lattice_boxes_) {
      const uint32_t block = box.block;
      const LatticeIndex o = box.origin;
      const uint32_t h = box.size;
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
          if (has_lattice_vertex(block, at(m, m), id))
            found.push_back(HangingNode{id, 4, {lattice_vertex(block, fc[0]), lattice_vertex(block, fc[1]),
                                                  lattice_vertex(block, fc[2]), lattice_vertex(block, fc[3])}});
          for (int e = 0; e < 4; ++e) {
            const LatticeIndex a = fc[e], b = fc[(e + 1) % 4];
            if (has_lattice_vertex(block, {(a.i + b.i) / 2, (a.j + b.j) / 2, (a.k + b.k) / 2}, id))
              found.push_back(HangingNode{id, 2, {lattice_vertex(block, a), lattice_vertex(block, b), 0, 0}});
          }
        }
    }
    std::stable_sort(found.begin(), found.end(), [](const HangingNode& a, const HangingNode& b) { return a.vertex < b.vertex; });
    for (size_t i = 0; i < found.size(); ++i)
      if (i == 0 || found[i].vertex != found[i - 1].vertex) mesh_.hanging.push_back(found[i]);
  }

  const CellTree& tree_;
  const Lattice& lattice_;
  const SurfaceIndex& surfaces_;
  const CornerField& corners_;
  const FinalSplitOptions& options_;
  FinalSplitStats& stats_;
  HexMesh mesh_;
  // Creation order of ids is fixed by the call order; the maps only find what was created.
  FlatMap<uint64_t, uint32_t, Hash64> lattice_ids_{kNoKey};
  FlatMap<Key2, uint32_t, HashPair64> edge_ids_{{kNoKey, kNoKey}};
  FlatMap<uint64_t, uint32_t, Hash64> derived_edges_{kNoKey};  // (a << 32) | b, a <= b
  FlatMap<Quad4, uint32_t, Quad4Hash> derived_quads_{kNoQuad};                    // faces of <= 4 ids
  FlatMap<SmallFace, uint32_t, SmallFaceHash> derived_faces_{SmallFace{{}, UINT32_MAX}};  // 5 to kMax ids
  std::unordered_map<std::vector<uint32_t>, uint32_t, VectorHash> derived_faces_large_;
  struct LatticeBox {
    uint32_t block;
    LatticeIndex origin;
    uint32_t size;
  };
  std::vector<LatticeBox> lattice_boxes_;  // the hexes made whole from lattice points (where hanging nodes may sit)
  FlatMap<Key2, int8_t, HashPair64> face_decision_{{kNoKey, kNoKey}};
  FlatMap<uint64_t, int32_t, Hash64> snapped_{kNoKey};  // lattice key -> region after snapping
  FlatMap<uint64_t, uint8_t, Hash64> thin_snapped_{kNoKey};   // corners the thin-part repair snapped
  FlatMap<uint64_t, uint8_t, Hash64> thin_forbidden_{kNoKey};  // corners it may not snap (see retry_thin_snaps)
  std::vector<uint64_t> kept_bridge_corners_;                  // corners of the faces of the last kept bridges
  int64_t plain_case_cells_ = 0;
};

}  // namespace

HexMesh build_final_mesh(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                         const FinalSplitOptions& options, FinalSplitStats& stats) {
  return MeshAssembler(tree, surfaces, corners, options, stats).run();
}

}  // namespace hexref
