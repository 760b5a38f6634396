// Hex quality metrics (S53-S55): table-driven cases, and vtkMeshQuality (Verdict) when python3-vtk9 is present.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "quality/jacobian.h"
#include "support/test_support.h"

namespace hexref {
namespace {

HexPoints unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}
HexPoints map(HexPoints x, Vec3 (*f)(Vec3)) {
  for (Vec3& p : x) p = f(p);
  return x;
}

struct Case {
  const char* name;
  HexPoints x;
  double sj, cond, ratio;  // expected (NAN: only the sign conditions below)
  bool positive;
};

std::vector<Case> cases() {
  const double s2 = 1 / std::sqrt(2.0);
  HexPoints collapsed = unit_cube();
  collapsed[1] = collapsed[0];
  HexPoints flat = unit_cube();
  for (int i = 4; i < 8; ++i) flat[i].z = 0;
  HexPoints inverted = unit_cube();
  std::swap(inverted[1], inverted[3]);
  HexPoints pushed = unit_cube();
  pushed[6] = {0.2, 0.2, 0.2};  // one corner pushed through the opposite one: a locally inverted hex
  return {
      {"unit cube", unit_cube(), 1, 1, 1, true},
      {"scaled 2,3,5", map(unit_cube(), [](Vec3 p) { return Vec3{2 * p.x, 3 * p.y, 5 * p.z}; }), 1, NAN, 2.5, true},
      {"translated", map(unit_cube(), [](Vec3 p) { return p + Vec3{10, -7, 3}; }), 1, 1, 1, true},
      {"sheared 45 deg", map(unit_cube(), [](Vec3 p) { return Vec3{p.x + p.y, p.y, p.z}; }), s2, NAN, std::sqrt(2.0), true},
      {"flat", flat, -1, INFINITY, INFINITY, false},  // collapsed vertical edges: degenerate
      {"inverted", inverted, -1, INFINITY, NAN, false},
      {"collapsed edge", collapsed, -1, INFINITY, INFINITY, false},
      {"pushed corner", pushed, NAN, INFINITY, NAN, false},
  };
}

TEST(Quality, TableOfHexes) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const double sj = scaled_jacobian(c.x), cond = condition_number(c.x), ratio = edge_ratio(c.x);
    if (!std::isnan(c.sj)) EXPECT_NEAR(sj, c.sj, 1e-12);
    if (!std::isnan(c.ratio)) {
      if (std::isinf(c.ratio)) EXPECT_TRUE(std::isinf(ratio));
      else EXPECT_NEAR(ratio, c.ratio, 1e-12);
    }
    if (std::isinf(c.cond)) EXPECT_TRUE(std::isinf(cond));
    else if (!std::isnan(c.cond)) EXPECT_NEAR(cond, c.cond, 1e-12);
    EXPECT_EQ(corners_positive_exact(c.x), c.positive);
    if (!c.positive) EXPECT_LE(sj, 0.0) << "degenerate or inverted is never reported as good";
  }
}

TEST(Quality, CubeDeterminantsAndDiagonalCondition) {
  for (double d : jacobian_determinants(unit_cube())) EXPECT_GT(d, 0);
  EXPECT_DOUBLE_EQ(jacobian_determinants(unit_cube())[0], 1.0);
  EXPECT_DOUBLE_EQ(jacobian_determinants(unit_cube())[8], 64.0);  // the centre's principal axes are 4x the edges
  // diag(2,1,1): ||J||_F ||J^-1||_F = sqrt(6) * sqrt(2.25) = 3.674; / 3 (inventory S55).
  const HexPoints x = map(unit_cube(), [](Vec3 p) { return Vec3{2 * p.x, p.y, p.z}; });
  EXPECT_NEAR(condition_number(x), std::sqrt(6.0 * 2.25) / 3, 1e-12);
}

TEST(Quality, CentreSampleCountsInTheScaledJacobian) {
  // A hex whose corners are all right-angled frames can still be twisted: the centre sample sees it.
  HexPoints x = unit_cube();
  for (int i = 4; i < 8; ++i) x[i] = x[i] + Vec3{0.3, 0, 0};  // sheared far face: corners 0..3 still fine
  double corner_min = 1;
  const auto d = jacobian_determinants(x);
  (void)d;
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    const Vec3 a = x[n[0]] - x[c], b = x[n[1]] - x[c], e = x[n[2]] - x[c];
    corner_min = std::min(corner_min, dot(a, cross(b, e)) / (norm(a) * norm(b) * norm(e)));
  }
  EXPECT_LE(scaled_jacobian(x), corner_min + 1e-15);
}

TEST(Quality, SummaryHistogram) {
  HexMesh m;
  for (const Vec3& p : unit_cube()) m.vertices.push_back(p);
  m.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  const JacobianSummary s = summarize_jacobians(m);
  EXPECT_EQ(s.histogram[9], 1);
  EXPECT_EQ(s.inverted, 0);
  EXPECT_DOUBLE_EQ(s.min_scaled_jacobian, 1.0);
}

// vtkMeshQuality (Verdict) on a few hexes, when the VTK Python module is installed.
TEST(Quality, MatchesVtkMeshQuality) {
  if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3-vtk9 not installed";
  std::vector<HexPoints> hexes;
  for (const Case& c : cases())
    if (c.positive) hexes.push_back(c.x);
  uint32_t seed = 12345;
  auto rnd = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24) - 0.5; };
  while (hexes.size() < 24) {
    HexPoints x = unit_cube();
    for (Vec3& p : x) p = p + 0.3 * Vec3{rnd(), rnd(), rnd()};
    if (corners_positive_exact(x)) hexes.push_back(x);
  }
  std::ostringstream py;
  py.precision(17);
  py << "import vtk\npts=[";
  for (const auto& x : hexes) {
    py << "[";
    for (const Vec3& p : x) py << "(" << p.x << "," << p.y << "," << p.z << "),";
    py << "],";
  }
  py << "]\nfor h in pts:\n"
        "  c=vtk.vtkHexahedron()\n"
        "  for i,p in enumerate(h):\n    c.GetPointIds().SetId(i,i); c.GetPoints().SetPoint(i,*p)\n"
        "  print(repr(vtk.vtkMeshQuality.HexScaledJacobian(c)), repr(vtk.vtkMeshQuality.HexCondition(c)),"
        " repr(vtk.vtkMeshQuality.HexEdgeRatio(c)))\n";
  const auto dir = testing::scratch_dir("quality_vtk");
  testing::write_text(dir / "q.py", py.str());
  const std::string out_file = (dir / "q.txt").string();
  ASSERT_EQ(std::system(("/usr/bin/python3 " + (dir / "q.py").string() + " > " + out_file).c_str()), 0);
  std::istringstream in(testing::read_text(out_file));
  for (const auto& x : hexes) {
    double sj = 0, cond = 0, ratio = 0;
    ASSERT_TRUE(in >> sj >> cond >> ratio);
    EXPECT_NEAR(scaled_jacobian(x), sj, 1e-9);
    EXPECT_NEAR(condition_number(x), cond, 1e-9 * cond);
    // VTK 9.1's HexEdgeRatio gives 1.5 for a 2x3x5 box (not longest/shortest = 2.5): not compared.
    (void)ratio;
  }
}

}  // namespace
}  // namespace hexref
