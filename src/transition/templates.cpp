#include "transition/templates.h"

#include <algorithm>

namespace hexref::transition {

namespace {

using Quad2 = std::array<std::array<int, 2>, 4>;  // 2D points in quarters of the cell

// The 2D 2-refinement strip on a square side of 4 quarters whose edge v = 4 is refined: below v = 2 two coarse
// quads; above, two quads from the coarse points to the half row (1,3) (2,3) (3,3) and four from it to the
// refined edge (the one added chord of the dual turns back to the refined edge: spec/transitions.md).
const std::array<Quad2, 2> kStripLower = {{{{{0, 2}, {2, 2}, {2, 3}, {1, 3}}}, {{{2, 2}, {4, 2}, {3, 3}, {2, 3}}}}};
const std::array<Quad2, 4> kStripUpper = {{{{{0, 2}, {1, 3}, {1, 4}, {0, 4}}},
                                            {{{1, 3}, {2, 3}, {2, 4}, {1, 4}}},
                                            {{{2, 3}, {3, 3}, {3, 4}, {2, 4}}},
                                            {{{3, 3}, {4, 2}, {4, 4}, {3, 4}}}}};
const std::array<Quad2, 2> kCoarseRow = {{{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}, {{{2, 0}, {4, 0}, {4, 2}, {2, 2}}}}};

// det[x1-x0, x3-x0, x4-x0] of a hex, exactly in integers.
int64_t corner_det(const TemplateHex& h) {
  int64_t a[3], b[3], c[3];
  for (int i = 0; i < 3; ++i) a[i] = h[1][i] - h[0][i], b[i] = h[3][i] - h[0][i], c[i] = h[4][i] - h[0][i];
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
TemplateHex mirrored(const TemplateHex& h) { return {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]}; }
TemplateHex oriented(const TemplateHex& h) { return corner_det(h) < 0 ? mirrored(h) : h; }

// A hex from two quads: bottom (0..3) and top (4..7), corresponding corners joined by edges.
TemplateHex from_quads(const std::array<Point8, 4>& lo, const std::array<Point8, 4>& hi) {
  return oriented({lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]});
}
Point8 eighths(int x4, int y4, int z4) { return {2 * x4, 2 * y4, 2 * z4}; }  // from quarters

std::vector<TemplateHex> plain_template() {
  std::vector<TemplateHex> out;
  for (int o = 0; o < 8; ++o) {
    const int x = (o & 1) * 4, y = ((o >> 1) & 1) * 4, z = ((o >> 2) & 1) * 4;
    out.push_back(from_quads({Point8{x, y, z}, {x + 4, y, z}, {x + 4, y + 4, z}, {x, y + 4, z}},
                             {Point8{x, y, z + 4}, {x + 4, y, z + 4}, {x + 4, y + 4, z + 4}, {x, y + 4, z + 4}}));
  }
  return out;
}

// Face z = max refined: two passes of the strip. Pass 1, the strip in (x, z) extruded along y in two coarse steps;
// pass 2, in each column of the four upper quads Q (bottom edge Q0 Q1 at s = 0, refined edge Q3 Q2 at s = 1), the
// strip in (y, s) extruded across Q: the top shows the 4x4 grid, the sides y = 0, 4 the strip, x = 0, 4 the strip.
std::vector<TemplateHex> face_template() {
  std::vector<TemplateHex> out;
  auto extrude_y = [&](const Quad2& q, int y0, int y1) {
    std::array<Point8, 4> lo, hi;
    for (int i = 0; i < 4; ++i) lo[i] = eighths(q[i][0], y0, q[i][1]), hi[i] = eighths(q[i][0], y1, q[i][1]);
    out.push_back(from_quads(lo, hi));
  };
  for (int y0 : {0, 2}) {
    for (const Quad2& q : kCoarseRow) extrude_y(q, y0, y0 + 2);
    for (const Quad2& q : kStripLower) extrude_y(q, y0, y0 + 2);
  }
  for (const Quad2& col : kStripUpper) {
    // Point of the column at side a (0: edge Q0-Q3, 1: edge Q1-Q2), level s in halves (0, 1, 2), depth y (quarters).
    auto at = [&](int a, int s2, int y4) {
      const auto& b = col[a == 0 ? 0 : 1];
      const auto& t = col[a == 0 ? 3 : 2];
      // (x, z) = b + s (t - b), in eighths: 2 b + s2 (t - b)
      return Point8{2 * b[0] + s2 * (t[0] - b[0]), 2 * y4, 2 * b[1] + s2 * (t[1] - b[1])};
    };
    auto strip_quad = [&](const Quad2& q, int a) {  // q in (y, v) with v in 2..4, v = 2 + s
      std::array<Point8, 4> r;
      for (int i = 0; i < 4; ++i) r[i] = at(a, q[i][1] - 2, q[i][0]);
      return r;
    };
    for (const Quad2& q : kStripLower) out.push_back(from_quads(strip_quad(q, 0), strip_quad(q, 1)));
    for (const Quad2& q : kStripUpper) out.push_back(from_quads(strip_quad(q, 0), strip_quad(q, 1)));
  }
  return out;
}

// Edge x at y = z = max refined (quarters): the three far quarters plain (6 hexes); the near quarter
// [0,4]x[2,4]x[2,4] holds a frustum at each end (its coarse end face to the unit cross-section), two unit cubes
// along the edge, and four hexes between the unit cubes, the frusta and the coarse faces, split by the plane y = z.
std::vector<TemplateHex> edge_template() {
  std::vector<TemplateHex> out;
  for (const auto& [y, z] : {std::pair{0, 0}, std::pair{2, 0}, std::pair{0, 2}})
    for (int x : {0, 2})
      out.push_back(from_quads({eighths(x, y, z), eighths(x + 2, y, z), eighths(x + 2, y + 2, z), eighths(x, y + 2, z)},
                               {eighths(x, y, z + 2), eighths(x + 2, y, z + 2), eighths(x + 2, y + 2, z + 2),
                                eighths(x, y + 2, z + 2)}));
  // One half (x in 0..2 quarters) and its mirror x -> 4 - x.
  const std::vector<std::array<std::array<int, 3>, 8>> half = {
      // frustum: end face x = 0 ([2,4]^2) to the unit face x = 1 ([3,4]^2)
      {{{0, 2, 2}, {0, 4, 2}, {0, 4, 4}, {0, 2, 4}, {1, 3, 3}, {1, 4, 3}, {1, 4, 4}, {1, 3, 4}}},
      // unit cube along the edge
      {{{1, 3, 3}, {2, 3, 3}, {2, 4, 3}, {1, 4, 3}, {1, 3, 4}, {2, 3, 4}, {2, 4, 4}, {1, 4, 4}}},
      // above the plane y = z: the top face's lower strip quad and the front face y = 2
      {{{0, 2, 2}, {2, 2, 2}, {2, 3, 3}, {1, 3, 3}, {0, 2, 4}, {2, 2, 4}, {2, 3, 4}, {1, 3, 4}}},
      // below it: the back face's lower strip quad and the bottom face z = 2
      {{{0, 2, 2}, {2, 2, 2}, {2, 3, 3}, {1, 3, 3}, {0, 4, 2}, {2, 4, 2}, {2, 4, 3}, {1, 4, 3}}}};
  for (bool mirror : {false, true})
    for (const auto& h : half) {
      TemplateHex t;
      for (int i = 0; i < 8; ++i) t[i] = eighths(mirror ? 4 - h[i][0] : h[i][0], h[i][1], h[i][2]);
      out.push_back(oriented(t));
    }
  return out;
}

}  // namespace

const char* template_name(TemplateKind k) {
  switch (k) {
    case TemplateKind::Plain: return "plain";
    case TemplateKind::Edge: return "edge";
    case TemplateKind::Face: return "face";
  }
  return "?";
}

const std::vector<TemplateHex>& canonical_template(TemplateKind k) {
  static const std::array<std::vector<TemplateHex>, kTemplateKinds> table = {plain_template(), edge_template(),
                                                                             face_template()};
  return table[static_cast<int>(k)];
}

Point8 CubeSymmetry::apply(const Point8& p) const {
  Point8 q;
  for (int i = 0; i < 3; ++i) q[i] = flip[i] ? 8 - p[perm[i]] : p[perm[i]];
  return q;
}

bool CubeSymmetry::reflects() const {
  int inversions = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) inversions += perm[i] > perm[j];
  const int flips = int(flip[0]) + int(flip[1]) + int(flip[2]);
  return (inversions + flips) % 2 == 1;
}

const std::vector<CubeSymmetry>& cube_symmetries() {
  static const std::vector<CubeSymmetry> all = [] {
    std::vector<CubeSymmetry> v;
    std::array<int, 3> p{0, 1, 2};
    do
      for (int f = 0; f < 8; ++f) v.push_back({p, {bool(f & 1), bool(f & 2), bool(f & 4)}});
    while (std::next_permutation(p.begin(), p.end()));
    return v;
  }();
  return all;
}

uint16_t edges_of_face(int face) {
  const int a = face / 2, s = face % 2, b = (a + 1) % 3, c = (a + 2) % 3;
  uint16_t m = 0;
  for (int side = 0; side < 2; ++side) {
    m |= uint16_t(1u << edge_index(b, side, s));  // along b: sides of (b+1)%3 = c, then (b+2)%3 = a
    m |= uint16_t(1u << edge_index(c, s, side));  // along c: sides of (c+1)%3 = a, then (c+2)%3 = b
  }
  return m;
}

Refinement canonical_refinement(TemplateKind k) {
  switch (k) {
    case TemplateKind::Plain: return {};
    case TemplateKind::Edge: return {0, uint16_t(1u << edge_index(0, 1, 1))};
    case TemplateKind::Face: return {uint8_t(1u << face_index(2, 1)), edges_of_face(face_index(2, 1))};
  }
  return {};
}

namespace {
// The centre of face f / edge e in eighths, and back.
Point8 face_centre(int f) {
  Point8 p{4, 4, 4};
  p[f / 2] = 8 * (f % 2);
  return p;
}
Point8 edge_centre(int e) {
  const int a = e / 4, sb = (e / 2) % 2, sc = e % 2;
  Point8 p{4, 4, 4};
  p[(a + 1) % 3] = 8 * sb;
  p[(a + 2) % 3] = 8 * sc;
  return p;
}
}  // namespace

Refinement transform(const Refinement& r, const CubeSymmetry& s) {
  Refinement out;
  for (int f = 0; f < 6; ++f)
    if (r.faces >> f & 1)
      for (int g = 0; g < 6; ++g)
        if (s.apply(face_centre(f)) == face_centre(g)) out.faces |= uint8_t(1u << g);
  for (int e = 0; e < 12; ++e)
    if (r.edges >> e & 1)
      for (int g = 0; g < 12; ++g)
        if (s.apply(edge_centre(e)) == edge_centre(g)) out.edges |= uint16_t(1u << g);
  return out;
}

bool match_template(const Refinement& r, TemplateKind& kind, CubeSymmetry& symmetry) {
  struct Entry {
    Refinement r;
    TemplateKind kind;
    CubeSymmetry symmetry;
  };
  // The realisable refinements, each with its first (template, symmetry) in the fixed order: deterministic.
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
    for (TemplateKind k : {TemplateKind::Plain, TemplateKind::Edge, TemplateKind::Face})
      for (const CubeSymmetry& s : cube_symmetries()) {
        const Refinement image = transform(canonical_refinement(k), s);
        if (std::none_of(t.begin(), t.end(), [&](const Entry& e) { return e.r == image; })) t.push_back({image, k, s});
      }
    return t;
  }();
  for (const Entry& e : table)
    if (e.r == r) {
      kind = e.kind;
      symmetry = e.symmetry;
      return true;
    }
  return false;
}

std::vector<TemplateHex> placed_template(TemplateKind k, const CubeSymmetry& s) {
  std::vector<TemplateHex> out;
  for (const TemplateHex& h : canonical_template(k)) {
    TemplateHex t;
    for (int i = 0; i < 8; ++i) t[i] = s.apply(h[i]);
    out.push_back(s.reflects() ? mirrored(t) : t);
  }
  return out;
}

std::vector<std::array<Point8, 4>> face_pattern(const Refinement& r, int face) {
  const int a = face / 2, s = face % 2, b = (a + 1) % 3, c = (a + 2) % 3;
  auto point = [&](int u4, int v4) {  // face coordinates in quarters: u along b, v along c
    Point8 p;
    p[a] = 8 * s;
    p[b] = 2 * u4;
    p[c] = 2 * v4;
    return p;
  };
  std::vector<std::array<Point8, 4>> out;
  auto add = [&](const Quad2& q, auto map) {
    std::array<Point8, 4> r4;
    for (int i = 0; i < 4; ++i) {
      const auto [u, v] = map(q[i][0], q[i][1]);
      r4[i] = point(u, v);
    }
    out.push_back(r4);
  };
  if (r.faces >> face & 1) {
    for (int u = 0; u < 4; ++u)
      for (int v = 0; v < 4; ++v) out.push_back({point(u, v), point(u + 1, v), point(u + 1, v + 1), point(u, v + 1)});
    return out;
  }
  // Which of the face's edges are refined: along b at c side 0/1, along c at b side 0/1.
  std::vector<std::pair<bool, int>> refined;  // (along b, side of the other face axis)
  for (int side = 0; side < 2; ++side) {
    if (r.edges >> edge_index(b, side, s) & 1) refined.push_back({true, side});
    if (r.edges >> edge_index(c, s, side) & 1) refined.push_back({false, side});
  }
  if (refined.empty()) {
    for (int u : {0, 2})
      for (int v : {0, 2}) out.push_back({point(u, v), point(u + 2, v), point(u + 2, v + 2), point(u, v + 2)});
    return out;
  }
  if (refined.size() > 1) return {};  // no template shows it
  const auto [along_b, side] = refined[0];
  // The strip's (x, v) with the refined edge at v = 4, mapped onto the face.
  auto map = [&, along_b = along_b, side = side](int x, int v) {
    const int w = side ? v : 4 - v;
    return along_b ? std::pair{x, w} : std::pair{w, x};
  };
  for (const Quad2& q : kCoarseRow) add(q, map);
  for (const Quad2& q : kStripLower) add(q, map);
  for (const Quad2& q : kStripUpper) add(q, map);
  return out;
}

}  // namespace hexref::transition
