#include "exact/rational_geometry.h"

#include <gtest/gtest.h>

namespace hexref::scaffold {
namespace {

const Box3 kUnit{{0, 0, 0}, {1, 1, 1}};

QPlane plane(int a, int b, int c, const mpq_class& d) { return {{a, b, c}, d}; }

TEST(ExactPolytope, BoxHasTheBoxVolumeAndOutwardFaces) {
  const ConvexPolytope p = box_polytope({{-1, 0, 2}, {3, 0.5, 4}});
  EXPECT_EQ(volume(p), mpq_class(4) * mpq_class(1, 2) * 2);
  ASSERT_EQ(p.faces.size(), 6u);
  // Every face's plane (box_plane) holds its vertices at value 0 and the other vertices inside.
  const Box3 b{{-1, 0, 2}, {3, 0.5, 4}};
  for (const auto& f : p.faces) {
    const QPlane pl = box_plane(b, f.label);
    for (uint32_t v : f.loop) EXPECT_EQ(sgn(pl.value(p.vertices[v])), 0);
    for (const QPoint& q : p.vertices) EXPECT_LE(sgn(pl.value(q)), 0);
  }
}

TEST(ExactPolytope, HalfCubeKeepsSixFaces) {
  ConvexPolytope p = box_polytope(kUnit);
  clip(p, plane(1, 0, 0, mpq_class(1, 3)), 7);  // x <= 1/3
  EXPECT_EQ(volume(p), mpq_class(1, 3));
  EXPECT_EQ(p.faces.size(), 6u);
  EXPECT_EQ(p.vertices.size(), 8u);
  int cut = 0;
  for (const auto& f : p.faces) cut += f.label == 7;
  EXPECT_EQ(cut, 1);
}

TEST(ExactPolytope, CornerCutIsATetrahedron) {
  ConvexPolytope p = box_polytope(kUnit);
  clip(p, plane(1, 1, 1, 1), 0);
  EXPECT_EQ(volume(p), mpq_class(1, 6));
  EXPECT_EQ(p.faces.size(), 4u);
  EXPECT_EQ(p.vertices.size(), 4u);
}

TEST(ExactPolytope, TouchingPlanesKeepOrEmpty) {
  ConvexPolytope p = box_polytope(kUnit);
  clip(p, plane(1, 1, 1, 3), 0);  // touches the far corner: nothing removed
  EXPECT_EQ(volume(p), 1);
  EXPECT_EQ(p.faces.size(), 6u);
  clip(p, plane(1, 1, 1, 0), 0);  // keeps only the corner at the origin: no interior left
  EXPECT_TRUE(p.empty());
}

TEST(ExactPolytope, PlaneThroughAnEdgeCutsAPrism) {
  ConvexPolytope p = box_polytope(kUnit);
  clip(p, plane(1, -1, 0, 0), 0);  // x <= y: through the edges x = y = 0 and x = y = 1
  EXPECT_EQ(volume(p), mpq_class(1, 2));
  EXPECT_EQ(p.faces.size(), 5u);
  EXPECT_EQ(p.vertices.size(), 6u);
}

TEST(ExactPolygon, ClipKeepsTheInsideAndTouchingPoints) {
  const std::vector<QPoint> tri = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const auto half = clip_polygon(tri, plane(1, 0, 0, 1));
  ASSERT_EQ(half.size(), 4u);
  EXPECT_TRUE(clip_polygon(tri, plane(-1, 0, 0, -3)).empty());     // x >= 3: nothing
  EXPECT_EQ(clip_polygon(tri, plane(-1, 0, 0, -2)).size(), 1u);    // x >= 2: the corner only (closed)
}

TEST(ExactPoint, BisectorIsEquidistant) {
  const QPoint a{1, 2, 3}, b{mpq_class(-1, 4), 5, 0};
  const QPlane h = bisector(a, b);
  const QPoint m = mpq_class(1, 2) * (a + b);
  EXPECT_EQ(sgn(h.value(m)), 0);
  EXPECT_LT(sgn(h.value(a)), 0);
  EXPECT_GT(sgn(h.value(b)), 0);
}

TEST(ExactPoint, ToDoubleRoundsToNearest) {
  const QPoint third{mpq_class(1, 3), mpq_class(2, 3), mpq_class(-1, 3)};
  const Vec3 d = to_double(third);
  EXPECT_EQ(d.x, 1.0 / 3);
  EXPECT_EQ(d.y, 2.0 / 3);
  EXPECT_EQ(d.z, -1.0 / 3);
}

}  // namespace
}  // namespace hexref::scaffold
