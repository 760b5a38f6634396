#include "subdivide/face_decisions.h"

#include <algorithm>
#include <string>

#include "core/hex_mesh.h"
#include "subdivide/boundary_cell.h"

namespace hexref {

CutSides separating_sides(const SurfaceIndex& surfaces, const std::array<int, 8>& region, const CellTree& tree,
                          const Cell& cell) {
  int a = region[0], b = -1;
  for (int r : region)
    if (r != a) {
      if (b >= 0 && r != b) b = -2;
      if (b == -1) b = r;
    }
  if (b >= 0) {
    if (surfaces.parent_region(a) == b) return {a - 1, a, b};
    if (surfaces.parent_region(b) == a) return {b - 1, b, a};
  }
  const Vec3 where = tree.corner_point(cell, 0);
  const uint32_t size = tree.size_of(cell);
  const Box3 box = tree.lattice().cell_bounds(
      cell.block, cell.origin, {cell.origin.i + size, cell.origin.j + size, cell.origin.k + size});
  throw SurfacesTooClose("two surfaces pass through one cell near (" + std::to_string(where.x) + ", " +
                             std::to_string(where.y) + ", " + std::to_string(where.z) +
                             "): the objects are closer than the tolerance resolves; use a smaller "
                             "--tolerance, more --levels or --extra-levels",
                         box, cell.level);
}

std::pair<uint64_t, uint64_t> leaf_face_key(const std::array<uint64_t, 8>& key, int f) {
  int lo = 0;
  for (int i = 1; i < 4; ++i)
    if (key[kHexFaces[f][i]] < key[kHexFaces[f][lo]]) lo = i;
  return {key[kHexFaces[f][lo]], key[kHexFaces[f][(lo + 2) % 4]]};
}

struct FaceDecisions::FaceUsers {
  struct Use {
    int cell, face;
    uint32_t next;
  };
  std::vector<Use> uses;
  FlatMap<Key2, std::pair<uint32_t, uint32_t>, HashPair64> lists{{~uint64_t(0), ~uint64_t(0)}};  // (first, last)
  void add(const Key2& key, int cell, int face) {
    const uint32_t u = static_cast<uint32_t>(uses.size());
    uses.push_back({cell, face, UINT32_MAX});
    auto [list, fresh] = lists.try_emplace(key, {u, u});
    if (!fresh) {
      uses[list->second].next = u;
      list->second = u;
    }
  }
};

FaceDecisions::FaceDecisions(const CellTree& tree, const SurfaceIndex& surfaces, const CornerField& corners,
                             CornerRegions& regions)
    : tree_(tree), surfaces_(surfaces), corners_(corners), regions_(regions) {}

std::array<int8_t, 6> FaceDecisions::joined(const std::array<uint64_t, 8>& corner_keys) const {
  std::array<int8_t, 6> d;
  for (int f = 0; f < 6; ++f) {
    const int8_t* found = decision_.find(leaf_face_key(corner_keys, f));
    d[f] = found ? *found : int8_t(-1);
  }
  return d;
}

void FaceDecisions::release() {
  decltype(decision_) empty{{~uint64_t(0), ~uint64_t(0)}};
  std::swap(decision_, empty);
}

void FaceDecisions::decide() {
  constexpr int kRounds = 32;  // snapping one corner can make a new bridge next to it; bounded
  for (int round = 0; round < kRounds; ++round)
    if (!decide_once(round + 1 < kRounds)) break;
}

bool FaceDecisions::read_cut_cell(const Cell& cell, CutCell& info) const {
  const Lattice& lattice = tree_.lattice();
  std::array<int, 8> region;
  info.block = cell.block;
  for (int c = 0; c < 8; ++c) {
    info.corner[c] = tree_.corner(cell, c);
    info.key[c] = lattice.key(cell.block, info.corner[c]);
    region[c] = regions_.region(info.key[c]);
  }
  if (std::all_of(region.begin(), region.end(), [&](int r) { return r == region[0]; })) return false;
  const CutSides sides = separating_sides(surfaces_, region, tree_, cell);
  info.inner = sides.inner;
  info.outer = sides.outer;
  for (int c = 0; c < 8; ++c) {
    info.inside[c] = region[c] == info.inner;
    info.value[c] = corners_.at(info.key[c]).distance;
  }
  return true;
}

// One round: decider, bridge flips; with `snap`, snap a corner of each face whose bridge no flip avoids and
// return true to ask for another round.
bool FaceDecisions::decide_once(bool snap) {
  decision_.clear();
  bridge_flips_ = 0;
  bridges_kept_ = 0;
  kept_bridge_corners_.clear();
  std::vector<CutCell> cells;
  FaceUsers users;
  for (int32_t leaf : tree_.leaves()) {
    CutCell info;
    if (!read_cut_cell(tree_.cells()[leaf], info)) continue;
    const std::array<int8_t, 6> d = decide_faces(info.inside, info.value);
    for (int f = 0; f < 6; ++f) {
      if (d[f] < 0) continue;
      const auto key = leaf_face_key(info.key, f);
      decision_.try_emplace(key, d[f]);
      users.add(key, static_cast<int>(cells.size()), f);
    }
    cells.push_back(info);
  }
  flip_bridges(cells, users);
  return snap_kept_bridges(cells, snap);
}

// A face making a bridge in a cell is flipped when the flip makes no bridge in its other cells; passes until
// nothing changes (at most 8).
void FaceDecisions::flip_bridges(const std::vector<CutCell>& cells, const FaceUsers& users) {
  for (int pass = 0; pass < 8; ++pass) {
    bool changed = false;
    for (size_t i = 0; i < cells.size(); ++i) {
      const std::array<int8_t, 6> d = decisions_of(cells[i]);
      for (int f = 0; f < 6; ++f) {
        if (!face_makes_bridge(cells[i].inside, d, f)) continue;
        const auto key = leaf_face_key(cells[i].key, f);
        const int8_t flipped = d[f] == 1 ? 0 : 1;
        bool allowed = true;
        for (uint32_t u = users.lists.find(key)->first; u != UINT32_MAX; u = users.uses[u].next) {
          const int j = users.uses[u].cell, g = users.uses[u].face;
          if (j == static_cast<int>(i)) continue;
          std::array<int8_t, 6> e = decisions_of(cells[j]);
          e[g] = flipped;
          allowed &= !face_makes_bridge(cells[j].inside, e, g);
        }
        if (!allowed) continue;
        decision_[key] = flipped;
        ++bridge_flips_;
        changed = true;
        break;  // this cell's decisions changed: re-read them on the next pass
      }
    }
    if (!changed) break;
  }
}

// Counts the bridges left and lists their faces' corners; with `snap`, snaps the corner of each such face nearest
// to the surface that may be snapped (a simple one first: an inverted hex is worse than a changed interface, which
// I-IFACE reports). True if a corner was snapped.
bool FaceDecisions::snap_kept_bridges(const std::vector<CutCell>& cells, bool snap) {
  bool snapped = false;
  for (const CutCell& c : cells) {
    const std::array<int8_t, 6> d = decisions_of(c);
    for (int f = 0; f < 6; ++f) {
      if (!face_makes_bridge(c.inside, d, f)) continue;
      ++bridges_kept_;
      for (int i = 0; i < 4; ++i) kept_bridge_corners_.push_back(c.key[kHexFaces[f][i]]);
      if (!snap) continue;
      std::array<int, 4> order;
      for (int i = 0; i < 4; ++i) order[i] = kHexFaces[f][i];
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        const double da = corners_.at(c.key[a]).distance, db = corners_.at(c.key[b]).distance;
        return da != db ? da < db : a < b;
      });
      for (const SnapRule rule : {SnapRule::Simple, SnapRule::Any}) {
        for (int k : order)
          if (regions_.snap({c.block, c.corner[k]}, c.inner, c.outer, rule)) {
            snapped = true;
            break;
          }
        if (snapped) break;
      }
    }
  }
  return snapped;
}

}  // namespace hexref
