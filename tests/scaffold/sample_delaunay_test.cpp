// The Delaunay triangulation of the samples: a sliver cell whose rounded determinant is 0 (its exact orientation
// is not) still gets a finite circumcentre. Found by the ASan+UBSan suites (CGAL's assertion fired in
// VoronoiScaffold.TorusNeedsLateralSplits); with NDEBUG the rounded construction gave NaN and infinite sites.
#include "scaffold/sample_delaunay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexref::scaffold {
namespace {

double squared(const Vec3& a, const Vec3& b) {
  const double x = a.x - b.x, y = a.y - b.y, z = a.z - b.z;
  return x * x + y * y + z * z;
}

TEST(SampleDelaunay, SliverWithARoundedZeroDeterminantHasAFiniteCircumcentre) {
  // r and s are 2^-52 off the point (0, 1, 1) in opposite directions: the products of the determinant,
  // (1 + e)(1 - e) = 1 - e^2, round to 1, so the rounded determinant is 0 while the exact one is -e^2.
  const double e = std::ldexp(1.0, -52);
  const std::vector<Vec3> samples = {{0, 0, 0}, {1, 0, 0}, {0, 1 + e, 1}, {0, 1, 1 - e}};
  const SampleDelaunay d = delaunay_of_samples(samples);
  ASSERT_EQ(d.tets.size(), 1u);
  const DelaunayTet& t = d.tets[0];
  ASSERT_TRUE(std::isfinite(t.circumcentre.x) && std::isfinite(t.circumcentre.y) && std::isfinite(t.circumcentre.z))
      << t.circumcentre.x << " " << t.circumcentre.y << " " << t.circumcentre.z;
  ASSERT_TRUE(std::isfinite(t.radius2));
  for (const Vec3& p : samples)  // equidistant from the four samples, up to the rounding of a far-away centre
    EXPECT_NEAR(squared(t.circumcentre, p) / t.radius2, 1.0, 1e-9);
}

}  // namespace
}  // namespace hexref::scaffold
