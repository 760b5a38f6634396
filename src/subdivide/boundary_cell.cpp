#include "subdivide/boundary_cell.h"

#include <map>
#include <numeric>

#include "core/hex_mesh.h"
#include "exact/compare_products.h"

namespace hexref {

namespace {

int edge_index(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kHexEdges[e][0] == a && kHexEdges[e][1] == b) || (kHexEdges[e][0] == b && kHexEdges[e][1] == a)) return e;
  return -1;
}

struct UnionFind {
  std::array<int, 8> parent;
  UnionFind() { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

// One cube face's boundary sequence (corners and cut points, CCW from outside) and its contour segments.
struct FaceContour {
  std::vector<int> sequence;
  std::map<int, int> partner;  // cut point -> the cut point its segment on this face joins
};

int8_t decide_face(int f, const std::array<bool, 8>& inside, const std::array<double, 8>& value) {
  const auto& q = kHexFaces[f];
  for (int i = 0; i < 4; ++i)
    if (inside[q[i]] == inside[q[(i + 1) % 4]]) return -1;
  // Alternating corners: the inside pair is (q0,q2) or (q1,q3).
  const int i0 = inside[q[0]] ? 0 : 1;
  // Inside corners joined iff the saddle of the bilinear interpolant is inside: |va vc| > |vb vd|.
  // A tie puts the saddle value at 0, which counts as outside (the tie rule of S38).
  const Sign saddle = exact::compare_abs_products(value[q[i0]], value[q[i0 + 2]], value[q[i0 + 1]], value[q[(i0 + 3) % 4]]);
  return saddle == Sign::Positive ? 1 : 0;
}

FaceContour face_contour(int f, const std::array<bool, 8>& inside, int8_t joined) {
  FaceContour fc;
  const auto& q = kHexFaces[f];
  std::vector<int> cuts;  // cut points in sequence order, cuts[i] after corner q[i] when present
  std::array<int, 4> cut_after{-1, -1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    fc.sequence.push_back(q[i]);
    const int a = q[i], b = q[(i + 1) % 4];
    if (inside[a] != inside[b]) {
      const int p = 8 + edge_index(a, b);
      fc.sequence.push_back(p);
      cuts.push_back(p);
      cut_after[i] = p;
    }
  }
  if (cuts.size() == 2) {
    fc.partner[cuts[0]] = cuts[1];
    fc.partner[cuts[1]] = cuts[0];
  } else if (cuts.size() == 4) {
    const int i0 = inside[q[0]] ? 0 : 1;
    // The corners that are cut off alone: the outside pair when the inside pair is joined.
    const int lone = joined == 1 ? (i0 + 1) % 2 : i0;
    for (int i = lone; i < 4; i += 2) {
      const int before = cut_after[(i + 3) % 4], after = cut_after[i];
      fc.partner[before] = after;
      fc.partner[after] = before;
    }
  }
  return fc;
}

}  // namespace

std::array<int8_t, 6> decide_faces(const std::array<bool, 8>& inside, const std::array<double, 8>& value) {
  std::array<int8_t, 6> joined;
  for (int f = 0; f < 6; ++f) joined[f] = decide_face(f, inside, value);
  return joined;
}

CellCut cut_boundary_cell(const std::array<bool, 8>& inside, const std::array<double, 8>& value) {
  return cut_boundary_cell(inside, value, decide_faces(inside, value));
}

namespace {
// Corner classes (pieces) for given face decisions: corners joined by uncut edges or across joined faces.
std::array<int, 8> corner_pieces(const std::array<bool, 8>& inside, const std::array<int8_t, 6>& joined) {
  UnionFind uf;
  for (const auto& e : kHexEdges)
    if (inside[e[0]] == inside[e[1]]) uf.unite(e[0], e[1]);
  for (int f = 0; f < 6; ++f) {
    const auto& q = kHexFaces[f];
    bool ambiguous = true;
    for (int i = 0; i < 4; ++i) ambiguous &= inside[q[i]] != inside[q[(i + 1) % 4]];
    if (!ambiguous) continue;
    const int i0 = inside[q[0]] ? 0 : 1;
    const int pair = joined[f] == 1 ? i0 : (i0 + 1) % 2;  // the diagonal pair joined across the face
    uf.unite(q[pair], q[pair + 2]);
  }
  std::array<int, 8> piece;
  for (int c = 0; c < 8; ++c) piece[c] = uf.find(c);
  return piece;
}
}  // namespace

bool face_makes_bridge(const std::array<bool, 8>& inside, const std::array<int8_t, 6>& joined, int f) {
  if (joined[f] < 0) return false;
  std::array<int8_t, 6> flipped = joined;
  flipped[f] = joined[f] == 1 ? 0 : 1;
  const std::array<int, 8> after = corner_pieces(inside, flipped);
  // The pair joined across f before: does it fall apart when f is flipped?
  const auto& q = kHexFaces[f];
  const int i0 = inside[q[0]] ? 0 : 1;
  const int pair = joined[f] == 1 ? i0 : (i0 + 1) % 2;
  return after[q[pair]] != after[q[pair + 2]];
}

CellCut cut_boundary_cell(const std::array<bool, 8>& inside, const std::array<double, 8>&,
                          const std::array<int8_t, 6>& decided) {
  CellCut cut;
  for (int e = 0; e < 12; ++e) cut.edge_cut[e] = inside[kHexEdges[e][0]] != inside[kHexEdges[e][1]];

  // Face regions: walk each face's boundary, jumping along contour segments.
  struct Region { int face; std::vector<int> cycle; std::vector<std::pair<int, int>> jumps; };
  std::vector<Region> regions;
  UnionFind pieces_of;
  for (int f = 0; f < 6; ++f) {
    cut.face_joined[f] = decided[f];
    const FaceContour fc = face_contour(f, inside, decided[f]);
    const int n = static_cast<int>(fc.sequence.size());
    auto position = [&](int v) { for (int i = 0; i < n; ++i) if (fc.sequence[i] == v) return i; return -1; };
    std::array<bool, 8> done{};
    for (int start_pos = 0; start_pos < n; ++start_pos) {
      const int start = fc.sequence[start_pos];
      if (start >= 8 || done[start]) continue;
      Region r{f, {}, {}};
      int pos = start_pos;
      do {
        const int v = fc.sequence[pos];
        r.cycle.push_back(v);
        if (v < 8) {
          done[v] = true;
          pos = (pos + 1) % n;
        } else {
          const int w = fc.partner.at(v);
          r.cycle.push_back(w);
          r.jumps.push_back({v, w});
          pos = (position(w) + 1) % n;
        }
      } while (fc.sequence[pos] != start);
      for (int v : r.cycle)
        if (v < 8) pieces_of.unite(v, r.cycle[0]);
      regions.push_back(std::move(r));
    }
  }

  // Pieces: one per union-find class of corners, in order of their smallest corner.
  std::map<int, int> piece_index;
  for (int c = 0; c < 8; ++c) {
    const int root = pieces_of.find(c);
    if (!piece_index.count(root)) {
      piece_index[root] = static_cast<int>(cut.pieces.size());
      cut.pieces.push_back(CellPiece{inside[c], {}, {}});
    }
  }
  std::vector<std::map<int, int>> cap_next(cut.pieces.size());  // per piece: reversed jumps q -> p
  for (const Region& r : regions) {
    const int piece = piece_index[pieces_of.find(r.cycle[0])];
    cut.pieces[piece].faces.push_back(r.cycle);
    cut.pieces[piece].face_cube_face.push_back(r.face);
    for (const auto& [p, q] : r.jumps) cap_next[piece][q] = p;
  }
  // Caps: the reversed contour segments of a piece link into cycles, one cap polygon per loop.
  for (size_t piece = 0; piece < cut.pieces.size(); ++piece) {
    std::map<int, int>& next = cap_next[piece];
    while (!next.empty()) {
      std::vector<int> cycle;
      int v = next.begin()->first;
      while (next.count(v)) {
        cycle.push_back(v);
        const int w = next[v];
        next.erase(v);
        v = w;
      }
      cut.pieces[piece].faces.push_back(cycle);
      cut.pieces[piece].face_cube_face.push_back(-1);
    }
  }
  return cut;
}

}  // namespace hexref
