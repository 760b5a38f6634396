// The steepest ascent of a minimum (smooth/steepest_ascent.h): the nearest point of the gradients' hull.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "smooth/steepest_ascent.h"

namespace hexref {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

TEST(SteepestAscent, KnownHulls) {
  EXPECT_TRUE(shortest_in_hull({}).empty());
  const auto one = shortest_in_hull({{3, -4}});
  EXPECT_DOUBLE_EQ(one[0], 3);
  EXPECT_DOUBLE_EQ(one[1], -4);
  const auto square = shortest_in_hull({{1, 0}, {0, 1}});  // the segment's midpoint
  EXPECT_NEAR(square[0], 0.5, 1e-9);
  EXPECT_NEAR(square[1], 0.5, 1e-9);
  const auto opposed = shortest_in_hull({{1, 0, 0}, {-2, 0, 0}});  // a tie no direction breaks
  EXPECT_NEAR(dot(opposed, opposed), 0, 1e-18);
  // The nearest point is a vertex when the others lie beyond it: (1, 0) against (2, 1) and (3, -1).
  const auto vertex = shortest_in_hull({{2, 1}, {1, 0}, {3, -1}});
  EXPECT_NEAR(vertex[0], 1, 1e-9);
  EXPECT_NEAR(vertex[1], 0, 1e-9);
}

// Random sets (fixed sequence): along the result every vector rises at least as fast as the result's squared
// length (its optimality condition), and no point of the hull on a fine grid of weights is nearer the origin.
TEST(SteepestAscent, RandomSetsMeetTheOptimalityCondition) {
  uint32_t seed = 11;
  auto rnd = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24) - 0.5; };
  for (int trial = 0; trial < 200; ++trial) {
    const size_t dim = 2 + trial % 5;
    std::vector<std::vector<double>> g(3, std::vector<double>(dim));
    for (auto& v : g)
      for (double& c : v) c = rnd() + (trial % 2 ? 0.3 : 0.0);  // odd trials: a common ascent exists
    const auto x = shortest_in_hull(g);
    const double xx = dot(x, x);
    for (const auto& v : g) EXPECT_GE(dot(v, x), xx - 1e-9) << "trial " << trial;
    double nearest = INFINITY;
    for (int a = 0; a <= 50; ++a)
      for (int b = 0; a + b <= 50; ++b) {
        std::vector<double> p(dim);
        for (size_t k = 0; k < dim; ++k) p[k] = (a * g[0][k] + b * g[1][k] + (50 - a - b) * g[2][k]) / 50;
        nearest = std::min(nearest, dot(p, p));
      }
    EXPECT_LE(xx, nearest + 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace hexref
