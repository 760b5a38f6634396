#include "invariants/face_coverage.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace hexref {

namespace {

using FaceKey = std::array<uint32_t, 4>;

// Hanging-node constraints as sorted (key, vertex) lists; a repeated key keeps its last node, as a map would.
struct Constraints {
  std::vector<std::pair<std::pair<uint32_t, uint32_t>, uint32_t>> edge_node;
  std::vector<std::pair<FaceKey, uint32_t>> face_node;
  std::vector<char> master;  // per vertex id: a master of some declared node

  // Edge nodes only (HangingEdges), or faces and masters too (covers).
  explicit Constraints(const HexMesh& mesh, bool edges_only = false) {
    for (const HangingNode& h : mesh.hanging) {
      if (h.kind == 2) edge_node.push_back({edge_key(h.masters[0], h.masters[1]), h.vertex});
      if (edges_only) continue;
      for (int i = 0; i < h.kind && i < 4; ++i) {
        if (h.masters[i] >= master.size()) master.resize(size_t(h.masters[i]) + 1, 0);
        master[h.masters[i]] = 1;
      }
      if (h.kind == 4) {
        FaceKey k{h.masters[0], h.masters[1], h.masters[2], h.masters[3]};
        std::sort(k.begin(), k.end());
        face_node.push_back({k, h.vertex});
      }
    }
    auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(edge_node.begin(), edge_node.end(), by_key);
    std::stable_sort(face_node.begin(), face_node.end(), by_key);
  }
  static std::pair<uint32_t, uint32_t> edge_key(uint32_t a, uint32_t b) { return {std::min(a, b), std::max(a, b)}; }
  template <class List, class Key>
  static bool lookup(const List& list, const Key& key, uint32_t& out) {
    auto it = std::upper_bound(list.begin(), list.end(), key, [](const auto& k, const auto& x) { return k < x.first; });
    if (it == list.begin() || std::prev(it)->first != key) return false;
    out = std::prev(it)->second;
    return true;
  }
  bool edge(uint32_t a, uint32_t b, uint32_t& out) const { return lookup(edge_node, edge_key(a, b), out); }
  bool centre(const FaceKey& sorted, uint32_t& out) const { return lookup(face_node, sorted, out); }
  // Both covers need a declared node on the face's edges or centre, so all 4 corners are masters: most
  // boundary faces are refused here without a search.
  bool may_cover(const std::array<uint32_t, 4>& corners) const {
    for (uint32_t v : corners)
      if (v >= master.size() || !master[v]) return false;
    return true;
  }
};

// The entry of the face with these 4 ids when exactly one hex uses it.
bool single_face(const FaceTable& faces, FaceKey ids, uint32_t& entry) {
  std::sort(ids.begin(), ids.end());
  const FaceTable::Group g = faces.find(ids);
  if (g.size() != 1) return false;
  entry = g.begin;
  return true;
}

bool cover_four(const Constraints& c, const FaceTable& faces, const FaceKey& key, const std::array<uint32_t, 4>& cyc,
                FaceCover& out) {
  uint32_t centre;
  if (!c.centre(key, centre)) return false;
  for (int i = 0; i < 4; ++i) {
    uint32_t e1, e0;
    if (!c.edge(cyc[i], cyc[(i + 1) % 4], e1) || !c.edge(cyc[i], cyc[(i + 3) % 4], e0)) return false;
    if (!single_face(faces, {cyc[i], e1, centre, e0}, out.fine[i])) return false;
  }
  out.count = 4;
  return true;
}

bool cover_two(const Constraints& c, const FaceTable& faces, const std::array<uint32_t, 4>& cyc, FaceCover& out) {
  for (int i = 0; i < 2; ++i) {
    const uint32_t a = cyc[i], b = cyc[i + 1], d = cyc[(i + 2) % 4], e = cyc[(i + 3) % 4];  // edges a-b and d-e
    uint32_t m1, m2;
    if (!c.edge(a, b, m1) || !c.edge(d, e, m2)) continue;
    if (single_face(faces, {a, m1, m2, e}, out.fine[0]) && single_face(faces, {m1, b, d, m2}, out.fine[1])) {
      out.count = 2;
      return true;
    }
  }
  return false;
}

}  // namespace

HangingEdges::HangingEdges(const HexMesh& mesh) { midpoint_ = std::move(Constraints(mesh, true).edge_node); }

void HangingEdges::split(uint32_t a, uint32_t b, std::vector<std::pair<uint32_t, uint32_t>>& out) const {
  // Iterative, with a bound: a cyclic set of declarations (bad input) must not recurse without end.
  std::vector<std::pair<uint32_t, uint32_t>> todo = {{a, b}};
  for (int steps = 0; !todo.empty(); ++steps) {
    const auto [u, v] = todo.back();
    todo.pop_back();
    uint32_t m;
    if (steps < 64 && Constraints::lookup(midpoint_, Constraints::edge_key(u, v), m) && m != u && m != v) {
      todo.push_back({u, m});
      todo.push_back({m, v});
    } else {
      out.push_back(Constraints::edge_key(u, v));
    }
  }
}

namespace {

std::vector<uint32_t> open_faces_given(const FaceTable& faces, const std::vector<FaceCover>& covers) {
  std::vector<char> in_cover(faces.entries().size(), 0);
  for (const FaceCover& c : covers) {
    in_cover[c.coarse] = 1;
    for (int i = 0; i < c.count; ++i) in_cover[c.fine[i]] = 1;
  }
  std::vector<uint32_t> out;
  for (uint32_t entry : faces.single_entries())
    if (!in_cover[entry]) out.push_back(entry);
  return out;
}

}  // namespace

std::vector<uint32_t> open_faces(const HexMesh& mesh, const FaceTable& faces) {
  return open_faces_given(faces, covered_faces(mesh, faces));
}

MeshFaces::MeshFaces(const HexMesh& mesh)
    : table(mesh), covers(covered_faces(mesh, table)), open(open_faces_given(table, covers)) {}

std::vector<FaceCover> covered_faces(const HexMesh& mesh, const FaceTable& faces) {
  std::vector<FaceCover> covers;
  if (mesh.hanging.empty()) return covers;
  const Constraints constraints(mesh);
  for (uint32_t entry : faces.single_entries()) {
    const std::array<uint32_t, 4> cyc = FaceTable::cyclic(mesh, faces.entries()[entry]);
    if (!constraints.may_cover(cyc)) continue;
    FaceKey key = cyc;
    std::sort(key.begin(), key.end());
    FaceCover cover;
    cover.coarse = entry;
    if (cover_four(constraints, faces, key, cyc, cover) || cover_two(constraints, faces, cyc, cover))
      covers.push_back(cover);
  }
  return covers;
}

}  // namespace hexref
