#include "exact/ray_crossing.h"
#include "exact/ray_parity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fixtures.h"

namespace hexref {
namespace {

using exact::side_of_closed_surface;

// The same surface with shuffled triangles, rotated corners and reversed orientations: the answer must not change.
SurfaceMesh scrambled(SurfaceMesh m, unsigned seed) {
  std::mt19937 rng(seed);
  std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
  for (Tri& t : m.triangles) {
    std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    if (rng() % 2) std::swap(t[1], t[2]);
  }
  return m;
}

// Box [lo, hi): with p perturbed by (e^3, e, e^2), every coordinate moves up, so a point of the closed box is
// inside exactly when each coordinate is below the upper bound.
bool perturbed_inside_box(Vec3 p, Vec3 lo, Vec3 hi) {
  for (int k = 0; k < 3; ++k)
    if (!(lo[k] <= p[k] && p[k] < hi[k])) return false;
  return true;
}

TEST(RayParity, BoxGridPointsIncludingVerticesEdgesAndFaces) {
  const Vec3 lo{-1, 0, 0.5}, hi{1, 2, 1.5};
  const SurfaceMesh box = fixtures::box_surface(lo, hi, 4);  // surface grid step 0.5, 0.5, 0.25
  const SurfaceMesh other = scrambled(box, 3);
  int on_surface = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -2; j <= 10; ++j)
      for (int k = 0; k <= 8; ++k) {
        const Vec3 p{i * 0.25, j * 0.25, k * 0.25};  // hits every surface vertex, edge and face line
        const Sign expected = perturbed_inside_box(p, lo, hi) ? Sign::Negative : Sign::Positive;
        ASSERT_EQ(side_of_closed_surface(box, p), expected) << p.x << " " << p.y << " " << p.z;
        ASSERT_EQ(side_of_closed_surface(other, p), expected);
        bool on = true;
        for (int a = 0; a < 3; ++a) on = on && lo[a] <= p[a] && p[a] <= hi[a];
        if (on && !(lo.x < p.x && p.x < hi.x && lo.y < p.y && p.y < hi.y && lo.z < p.z && p.z < hi.z)) ++on_surface;
      }
  EXPECT_GT(on_surface, 50);
}

TEST(RayParity, OctahedronGridPoints) {
  const SurfaceMesh oct = fixtures::octahedron(1);
  const SurfaceMesh other = scrambled(oct, 5);
  int on_surface = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      for (int k = -10; k <= 10; ++k) {
        const Vec3 p{i / 8.0, j / 8.0, k / 8.0};
        const double s = std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z);  // exact: dyadic
        // On the surface the first-order change of |x|+|y|+|z| is sign(p_y) e (or +e when p_y = 0).
        const bool inside = s < 1 || (s == 1 && p.y < 0);
        if (s == 1) ++on_surface;
        const Sign expected = inside ? Sign::Negative : Sign::Positive;
        ASSERT_EQ(side_of_closed_surface(oct, p), expected) << p.x << " " << p.y << " " << p.z;
        ASSERT_EQ(side_of_closed_surface(other, p), expected);
      }
  EXPECT_GT(on_surface, 100);
}

TEST(RayParity, RaysThroughOctahedronVerticesAndEdges) {
  const SurfaceMesh oct = fixtures::octahedron(2);
  // Rays along +x through the vertex (2,0,0), and through the edges from it.
  EXPECT_EQ(side_of_closed_surface(oct, {0, 0, 0}), Sign::Negative);
  EXPECT_EQ(side_of_closed_surface(oct, {-1.5, 0, 0}), Sign::Negative);
  EXPECT_EQ(side_of_closed_surface(oct, {-3, 0, 0}), Sign::Positive);
  EXPECT_EQ(side_of_closed_surface(oct, {0, 1, 0}), Sign::Negative);
  EXPECT_EQ(side_of_closed_surface(oct, {-5, 1, 0}), Sign::Positive);
  EXPECT_EQ(side_of_closed_surface(oct, {0.5, 0, -1}), Sign::Negative);
  EXPECT_EQ(side_of_closed_surface(oct, {3, 0, 0}), Sign::Positive);
}

TEST(RayParity, RandomPointsAgainstSphereAndTorus) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const SurfaceMesh ball = fixtures::sphere(3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const double r = norm(p);
    if (r < 0.8) EXPECT_EQ(side_of_closed_surface(ball, p), Sign::Negative);
    if (r > 1.0) EXPECT_EQ(side_of_closed_surface(ball, p), Sign::Positive);
  }
  const double R = 1, r = 0.4;
  const SurfaceMesh ring = fixtures::torus(24, 12, R, r);
  std::uniform_real_distribution<double> w(-1.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{w(rng), w(rng), w(rng) * 0.4};
    const double d = std::hypot(std::hypot(p.x, p.y) - R, p.z);
    if (d < 0.5 * r) EXPECT_EQ(side_of_closed_surface(ring, p), Sign::Negative);
    if (d > 1.5 * r) EXPECT_EQ(side_of_closed_surface(ring, p), Sign::Positive);
  }
}

TEST(RayParity, CrossingIsIndependentOfCornerOrder) {
  const Vec3 a{0, 0, 0}, b{0, 1, 0}, c{0, 0, 1};  // in the plane x = 0, normal +x
  for (Vec3 p : {Vec3{-1, 0.2, 0.2}, Vec3{-1, 0, 0}, Vec3{-1, 0.5, 0.5}, Vec3{0, 0.2, 0.2}, Vec3{1, 0.2, 0.2},
                 Vec3{-1, 0, 0.5}, Vec3{-1, 0.5, 0}}) {
    const bool x = exact::perturbed_ray_crosses_triangle(p, a, b, c);
    EXPECT_EQ(exact::perturbed_ray_crosses_triangle(p, b, c, a), x);
    EXPECT_EQ(exact::perturbed_ray_crosses_triangle(p, c, a, b), x);
    EXPECT_EQ(exact::perturbed_ray_crosses_triangle(p, a, c, b), x);
    EXPECT_EQ(exact::perturbed_ray_crosses_triangle(p, c, b, a), x);
  }
  EXPECT_TRUE(exact::perturbed_ray_crosses_triangle({-1, 0.2, 0.2}, a, b, c));
  EXPECT_FALSE(exact::perturbed_ray_crosses_triangle({1, 0.2, 0.2}, a, b, c));
  // On the triangle: q = p + (e^3, ...) has moved past the plane x = 0.
  EXPECT_FALSE(exact::perturbed_ray_crosses_triangle({0, 0.2, 0.2}, a, b, c));
  // At the corner a: q = (.., e, e^2) is inside the projected triangle (y > 0, z > 0, y + z < 1).
  EXPECT_TRUE(exact::perturbed_ray_crosses_triangle({-1, 0, 0}, a, b, c));
  // A triangle parallel to the ray is never crossed.
  EXPECT_FALSE(exact::perturbed_ray_crosses_triangle({-1, 0.2, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

}  // namespace
}  // namespace hexref
