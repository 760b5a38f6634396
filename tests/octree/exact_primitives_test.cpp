// Unit tests of the exact primitives under the octree: triangle/box overlap, point/triangle distance sign,
// perturbed ray crossing. References are independent GMP computations (clipping, rational closest point).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "exact/point_triangle_distance.h"
#include "exact/ray_crossing.h"
#include "exact/triangle_box.h"
#include "octree/shapes.h"

namespace hexref::exact {
namespace {

using hexref::testing::reference_squared_distance;

using Q3 = std::array<mpq_class, 3>;

// Reference overlap: clip the triangle by the six closed half-spaces of the box in rationals (Sutherland-
// Hodgman keeps boundary points), non-empty result <=> the closed sets meet.
bool clip_reference(const Vec3& a, const Vec3& b, const Vec3& c, const Box3& box) {
  std::vector<Q3> poly;
  for (const Vec3& v : {a, b, c}) poly.push_back({mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)});
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {
      const mpq_class bound(side == 0 ? box.lo[k] : box.hi[k]);
      auto f = [&](const Q3& v) { return side == 0 ? mpq_class(v[k] - bound) : mpq_class(bound - v[k]); };
      std::vector<Q3> out;
      for (size_t i = 0; i < poly.size(); ++i) {
        const Q3& cur = poly[i];
        const Q3& nxt = poly[(i + 1) % poly.size()];
        const mpq_class fc = f(cur), fn = f(nxt);
        if (sgn(fc) >= 0) out.push_back(cur);
        if ((sgn(fc) > 0 && sgn(fn) < 0) || (sgn(fc) < 0 && sgn(fn) > 0)) {
          const mpq_class t = fc / (fc - fn);
          Q3 x;
          for (int j = 0; j < 3; ++j) x[j] = cur[j] + t * (nxt[j] - cur[j]);
          out.push_back(x);
        }
      }
      poly.swap(out);
      if (poly.empty()) return false;
    }
  return true;
}

TEST(TriangleBox, TouchingCasesCount) {
  const Box3 box{{0, 0, 0}, {1, 1, 1}};
  // Triangle in the plane of a face, overlapping it.
  EXPECT_TRUE(triangle_meets_box({0.2, 0.2, 1}, {3, 0.2, 1}, {0.2, 3, 1}, box));
  // Vertex touching a corner only.
  EXPECT_TRUE(triangle_meets_box({1, 1, 1}, {2, 1, 1}, {1, 2, 3}, box));
  // Edge touching a box edge only (crossing it).
  EXPECT_TRUE(triangle_meets_box({1.5, 0.5, 1.5}, {0.5, 1.5, 1.5}, {1, 1, 5}, box) ==
              clip_reference({1.5, 0.5, 1.5}, {0.5, 1.5, 1.5}, {1, 1, 5}, box));
  EXPECT_TRUE(triangle_meets_box({2, 0, 1}, {0, 2, 1}, {2, 2, 3}, box));   // edge through corner (1,1,1)
  EXPECT_FALSE(triangle_meets_box({2, 0.01, 1}, {0.01, 2, 1}, {2, 2, 3}, box) &&
               !clip_reference({2, 0.01, 1}, {0.01, 2, 1}, {2, 2, 3}, box));
  // Just outside: a plane x + y + z = 3 + tiny misses the corner.
  EXPECT_TRUE(triangle_meets_box({3, 0, 0}, {0, 3, 0}, {0, 0, 3}, box));
  EXPECT_FALSE(triangle_meets_box({3.0000000000000004, 0, 0}, {0, 3.0000000000000004, 0}, {0, 0, 3.0000000000000004}, box));
  // Triangle separated only by an edge-cross axis.
  EXPECT_FALSE(triangle_meets_box({1.6, -1, 0.5}, {-1, 1.6, 0.5}, {-1, 1.6, 0.6}, box) !=
               clip_reference({1.6, -1, 0.5}, {-1, 1.6, 0.5}, {-1, 1.6, 0.6}, box));
  // Large triangle enclosing the box's cross-section.
  EXPECT_TRUE(triangle_meets_box({-10, -10, 0.5}, {10, -10, 0.5}, {0, 10, 0.5}, box));
  // Empty box meets nothing.
  EXPECT_FALSE(triangle_meets_box({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, Box3{{1, 0, 0}, {0, 1, 1}}));
}

TEST(TriangleBox, DegenerateTrianglesAndFlatBoxes) {
  const Box3 box{{0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(triangle_meets_box({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, box));   // point inside
  EXPECT_FALSE(triangle_meets_box({1.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, box));  // point outside
  EXPECT_TRUE(triangle_meets_box({-1, -1, -1}, {2, 2, 2}, {0.5, 0.5, 0.5}, box));            // segment through
  EXPECT_FALSE(triangle_meets_box({1.5, 0, 0}, {0, 1.5, 2}, {0.75, 0.75, 1}, box) !=
               clip_reference({1.5, 0, 0}, {0, 1.5, 2}, {0.75, 0.75, 1}, box));
  const Box3 point{{0.25, 0.25, 0}, {0.25, 0.25, 0}};
  EXPECT_TRUE(triangle_meets_box({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, point));
  const Box3 off{{0.75, 0.75, 0}, {0.75, 0.75, 0}};
  EXPECT_FALSE(triangle_meets_box({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, off));
  const Box3 on_edge{{0.5, 0.5, 0}, {0.5, 0.5, 0}};
  EXPECT_TRUE(triangle_meets_box({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, on_edge));
}

// Random cases on a coarse grid (many exact touchings) and with random doubles, against clipping.
TEST(TriangleBox, AgreesWithRationalClipping) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> g(-2, 6);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  int agree = 0, touching_true = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 v[3];
    Box3 box;
    const bool grid = i % 2 == 0;
    auto coord = [&] { return grid ? g(rng) * 0.25 : u(rng); };
    for (auto& p : v) p = {coord(), coord(), coord()};
    if (i % 7 == 0) v[1].z = v[2].z = v[0].z;  // triangles in axis planes
    for (int k = 0; k < 3; ++k) {
      double s = coord(), t = coord();
      if (i % 11 == 0) t = s;  // flat boxes
      box.lo[k] = std::min(s, t);
      box.hi[k] = std::max(s, t);
    }
    const bool expected = clip_reference(v[0], v[1], v[2], box);
    ASSERT_EQ(triangle_meets_box(v[0], v[1], v[2], box), expected) << i;
    // Permuting corners must not matter.
    ASSERT_EQ(triangle_meets_box(v[2], v[0], v[1], box), expected) << i;
    ASSERT_EQ(triangle_meets_box(v[1], v[0], v[2], box), expected) << i;
    ++agree;
    touching_true += expected;
  }
  EXPECT_EQ(agree, 20000);
  EXPECT_GT(touching_true, 1000);
}

// ---------------------------------------------------------------------------------------------------------
TEST(PointTriangleDistance, ExactlyAtDistanceWIsZero) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  for (double w : {0.5, 0.1, 1e-300, 3.0, 0.3333333333333333}) {
    EXPECT_EQ(compare_squared_distance({0.25, 0.25, w}, a, b, c, w), Sign::Zero) << w;   // face region
    EXPECT_EQ(compare_squared_distance({0.25, 0.25, -w}, a, b, c, w), Sign::Zero) << w;
    EXPECT_EQ(compare_squared_distance({0.5, -w, 0}, a, b, c, w), Sign::Zero) << w;      // edge region
    EXPECT_EQ(compare_squared_distance({-w, 0.5, 0}, a, b, c, w), Sign::Zero) << w;
    EXPECT_EQ(compare_squared_distance({0.25, 0.25, std::nextafter(w, 0.0)}, a, b, c, w), Sign::Negative) << w;
    EXPECT_EQ(compare_squared_distance({0.25, 0.25, std::nextafter(w, 9.0)}, a, b, c, w), Sign::Positive) << w;
  }
  EXPECT_EQ(compare_squared_distance({-3, -4, 0}, a, b, c, 5), Sign::Zero);           // vertex region
  EXPECT_EQ(compare_squared_distance({-3, 0, -4}, a, b, c, 5), Sign::Zero);
  EXPECT_EQ(compare_squared_distance({1 + 3, 0, 4}, a, b, c, 5), Sign::Zero);         // beyond vertex b
  // (3,4,12): nearest is on the hypotenuse, dist^2 = 18 + 144 < 13^2.
  EXPECT_EQ(compare_squared_distance({3, 4, 12}, a, b, c, 13.0), Sign::Negative);
  EXPECT_EQ(compare_squared_distance({3, 4, 12}, a, b, c, std::sqrt(162.0)),
            sign_of_int(-cmp(mpq_class(std::sqrt(162.0)) * mpq_class(std::sqrt(162.0)), 162)));
  EXPECT_EQ(compare_squared_distance({0.5, 0.5, 0}, a, b, c, 0), Sign::Zero);         // on the hypotenuse
  EXPECT_EQ(compare_squared_distance({0.2, 0.2, 0}, a, b, c, 0), Sign::Zero);         // on the face
  EXPECT_EQ(compare_squared_distance({0.2, 0.2, 1e-320}, a, b, c, 0), Sign::Positive);
  // Edge region of a tilted edge: distance from (1,1,0) to line x + y = 1 in z = 0 is sqrt(1/2).
  EXPECT_EQ(compare_squared_distance({1, 1, 0}, a, b, c, std::sqrt(0.5)),
            sign_of_int(sgn(reference_squared_distance({1, 1, 0}, a, b, c) - mpq_class(std::sqrt(0.5)) * mpq_class(std::sqrt(0.5)))));
}

TEST(PointTriangleDistance, DegenerateTriangles) {
  // Collinear triangle = segment (0,0,0)-(2,0,0).
  const Vec3 a{0, 0, 0}, b{2, 0, 0}, c{1, 0, 0};
  EXPECT_EQ(compare_squared_distance({1, 3, 4}, a, b, c, 5), Sign::Zero);
  EXPECT_EQ(compare_squared_distance({-3, 4, 0}, a, b, c, 5), Sign::Zero);
  EXPECT_DOUBLE_EQ(squared_distance({1, 3, 4}, a, b, c), 25.0);
  // Point triangle.
  EXPECT_EQ(compare_squared_distance({3, 4, 0}, a, a, a, 5), Sign::Zero);
  EXPECT_DOUBLE_EQ(squared_distance({3, 4, 0}, a, a, a), 25.0);
}

TEST(PointTriangleDistance, AgreesWithRationalReference) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> g(-4, 4);
  int zeros = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool grid = i % 2 == 0;
    auto coord = [&] { return grid ? g(rng) * 0.5 : u(rng); };
    Vec3 p{coord(), coord(), coord()}, a{coord(), coord(), coord()}, b{coord(), coord(), coord()}, c{coord(), coord(), coord()};
    const mpq_class ref = reference_squared_distance(p, a, b, c);
    // w: the floating distance (a near tie), or a grid value (exact ties happen).
    double w = std::sqrt(squared_distance(p, a, b, c));
    if (grid && i % 4 == 0) w = g(rng) * 0.5;
    const Sign expected = sign_of_int(sgn(ref - mpq_class(w) * mpq_class(w)));
    ASSERT_EQ(compare_squared_distance(p, a, b, c, w), expected) << i;
    ASSERT_EQ(compare_squared_distance(p, b, c, a, w), expected) << i;
    zeros += expected == Sign::Zero;
    // Floating distance close to the rational one.
    const double f = squared_distance(p, a, b, c);
    ASSERT_NEAR(f, ref.get_d(), 1e-12 * (1 + ref.get_d())) << i << " p " << p.x << " " << p.y << " " << p.z << " a "
        << a.x << " " << a.y << " " << a.z << " b " << b.x << " " << b.y << " " << b.z << " c " << c.x << " " << c.y << " " << c.z;
  }
  EXPECT_GT(zeros, 100);
}

// ---------------------------------------------------------------------------------------------------------
TEST(RayCrossing, InteriorAndMiss) {
  const Vec3 a{1, 0, 0}, b{1, 1, 0}, c{1, 0, 1};
  EXPECT_TRUE(perturbed_ray_crosses_triangle({0, 0.2, 0.2}, a, b, c));
  EXPECT_FALSE(perturbed_ray_crosses_triangle({2, 0.2, 0.2}, a, b, c));  // behind
  EXPECT_FALSE(perturbed_ray_crosses_triangle({0, 0.8, 0.8}, a, b, c));  // outside the projection
  EXPECT_FALSE(perturbed_ray_crosses_triangle({0, 0.2, 0.2}, {1, 0, 0}, {2, 0, 0}, {1, 0, 1}));  // y-z degenerate
}

// Two triangles sharing an edge (a square split by its diagonal): a ray through the diagonal, through a
// shared vertex or along the outer edges crosses the union exactly as often as a generic ray would.
TEST(RayCrossing, SharedEdgesAndVerticesCountOnce) {
  const Vec3 q00{1, 0, 0}, q10{1, 1, 0}, q11{1, 1, 1}, q01{1, 0, 1};
  auto crossings = [&](Vec3 p) {
    return int(perturbed_ray_crosses_triangle(p, q00, q10, q11)) + int(perturbed_ray_crosses_triangle(p, q00, q11, q01));
  };
  EXPECT_EQ(crossings({0, 0.5, 0.5}), 1);  // on the diagonal
  EXPECT_EQ(crossings({0, 0.3, 0.3}), 1);
  // The square is [0,1]^2 in (y,z); perturbation moves (y,z) by (+eps, +eps^2): the low edges/corner are
  // entered, the high ones are not.
  EXPECT_EQ(crossings({0, 0, 0}), 1);
  EXPECT_EQ(crossings({0, 1, 1}), 0);
  EXPECT_EQ(crossings({0, 0, 0.5}), 1);
  EXPECT_EQ(crossings({0, 0.5, 0}), 1);
  EXPECT_EQ(crossings({0, 1, 0.5}), 0);
  EXPECT_EQ(crossings({0, 0.5, 1}), 0);
  // A point on the square itself: p + eps^3 in x is behind it.
  EXPECT_EQ(crossings({1, 0.5, 0.5}), 0);
  EXPECT_EQ(crossings({std::nextafter(1.0, 0.0), 0.5, 0.5}), 1);
}

}  // namespace
}  // namespace hexref::exact
