// Each transition template alone (spec/transitions.md): certified valid, conforming inside (every inner face shared
// by two hexes in opposite orientation), its boundary tiling each cube face with exactly the pattern the face's
// refinement asks for (so the finer, equal and coarser neighbours' faces match), volume the cube's; under every one
// of the 48 placements. Also the exact minimum scaled Jacobian each template has on the undeformed cube.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "exact/hex_validity.h"
#include "quality/hex_volume.h"
#include "quality/jacobian.h"
#include "transition/templates.h"

namespace hexref::transition {
namespace {

using Face = std::array<Point8, 4>;

std::array<Vec3, 8> corners(const TemplateHex& h) {
  std::array<Vec3, 8> x;
  for (int i = 0; i < 8; ++i) x[i] = {double(h[i][0]), double(h[i][1]), double(h[i][2])};
  return x;
}

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// The rotation of `f` starting at its smallest point, and of its reverse: equal iff same cycle, same direction.
Face canonical_cycle(const Face& f) {
  const int m = int(std::min_element(f.begin(), f.end()) - f.begin());
  return {f[m], f[(m + 1) % 4], f[(m + 2) % 4], f[(m + 3) % 4]};
}
Face reversed(const Face& f) { return {f[3], f[2], f[1], f[0]}; }

int cube_face_of(const Face& f) {
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side)
      if (std::all_of(f.begin(), f.end(), [&](const Point8& p) { return p[a] == 8 * side; })) return face_index(a, side);
  return -1;
}

// Every check of one placed template; returns its minimum scaled Jacobian.
double check_template(TemplateKind kind, const CubeSymmetry& s) {
  const std::vector<TemplateHex> hexes = placed_template(kind, s);
  const Refinement r = transform(canonical_refinement(kind), s);
  double min_sj = 1, volume = 0;
  std::map<Face, std::vector<Face>> faces;  // sorted points -> the oriented faces
  for (const TemplateHex& h : hexes) {
    EXPECT_TRUE(exact::hex_certified_valid(corners(h))) << template_name(kind);
    min_sj = std::min(min_sj, scaled_jacobian(corners(h)));
    volume += trilinear_volume(corners(h));
    for (const auto& q : kHexFaces) {
      const Face f = {h[q[0]], h[q[1]], h[q[2]], h[q[3]]};
      faces[sorted(f)].push_back(f);
    }
  }
  EXPECT_DOUBLE_EQ(volume, 512.0) << template_name(kind);
  std::array<std::set<Face>, 6> boundary;
  for (const auto& [key, list] : faces) {
    if (list.size() == 2) {
      EXPECT_EQ(canonical_cycle(list[0]), canonical_cycle(reversed(list[1]))) << template_name(kind) << ": inner face not opposite";
      continue;
    }
    EXPECT_EQ(list.size(), 1u) << template_name(kind) << ": a face shared by " << list.size() << " hexes";
    const int f = cube_face_of(list[0]);
    EXPECT_GE(f, 0) << template_name(kind) << ": an unshared face inside the cube";
    if (list.size() != 1 || f < 0) continue;
    boundary[f].insert(key);
  }
  for (int f = 0; f < 6; ++f) {
    std::set<Face> expected;
    for (const Face& q : face_pattern(r, f)) expected.insert(sorted(q));
    EXPECT_EQ(boundary[f], expected) << template_name(kind) << " face " << f;
  }
  return min_sj;
}

TEST(TransitionTemplates, EachIsValidConformingAndTilesItsFacesInEveryPlacement) {
  for (TemplateKind k : {TemplateKind::Plain, TemplateKind::Edge, TemplateKind::Face})
    for (const CubeSymmetry& s : cube_symmetries()) check_template(k, s);
}

// The counts and minimum scaled Jacobians listed in spec/transitions.md.
TEST(TransitionTemplates, CountsAndMinimumScaledJacobianAsListed) {
  const std::map<TemplateKind, std::pair<size_t, double>> listed = {
      {TemplateKind::Plain, {8, 1.0}},
      {TemplateKind::Edge, {14, 1 / std::sqrt(3.0)}},   // the end frusta
      {TemplateKind::Face, {32, 1 / std::sqrt(10.0)}}};  // the thin column hexes of the second pass
  for (const auto& [k, want] : listed) {
    const double sj = check_template(k, cube_symmetries()[0]);
    std::printf("%s: %zu hexes, min scaled Jacobian %.17g\n", template_name(k), canonical_template(k).size(), sj);
    EXPECT_EQ(canonical_template(k).size(), want.first) << template_name(k);
    EXPECT_NEAR(sj, want.second, 1e-12) << template_name(k);
  }
}

// Which refinements a template realises: exactly the plain, one-edge and one-face ones (with the face's edges).
TEST(TransitionTemplates, MatchingRealisesExactlyTheThreeConfigurations) {
  int realised = 0;
  for (int faces = 0; faces < 64; ++faces)
    for (int edges = 0; edges < 4096; ++edges) {
      TemplateKind k;
      CubeSymmetry s;
      const Refinement r{uint8_t(faces), uint16_t(edges)};
      if (!match_template(r, k, s)) continue;
      ++realised;
      EXPECT_EQ(transform(canonical_refinement(k), s), r);
    }
  EXPECT_EQ(realised, 1 + 12 + 6);
}

TEST(TransitionTemplates, AWrongTemplateFailsTheChecks) {
  // The checks can fail: the face template placed where an edge template is expected tiles its faces differently.
  const std::vector<TemplateHex> face = canonical_template(TemplateKind::Face);
  const Refinement edge = canonical_refinement(TemplateKind::Edge);
  std::set<Face> top;
  for (const TemplateHex& h : face)
    for (const auto& q : kHexFaces) {
      const Face f = {h[q[0]], h[q[1]], h[q[2]], h[q[3]]};
      if (cube_face_of(f) == face_index(2, 1)) top.insert(sorted(f));
    }
  std::set<Face> expected;
  for (const Face& q : face_pattern(edge, face_index(2, 1))) expected.insert(sorted(q));
  EXPECT_NE(top, expected);
}

}  // namespace
}  // namespace hexref::transition
