#include "exact/predicates.h"

#include <gtest/gtest.h>

#include <random>

namespace hexref::exact {

TEST(Orient3d, UnitTetrahedronIsPositive) {
  EXPECT_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), Sign::Positive);
  EXPECT_EQ(orient3d({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}), Sign::Negative);
}

TEST(Orient3d, CoplanarPointsAreZero) {
  EXPECT_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 7, 0}), Sign::Zero);
  EXPECT_EQ(orient3d({0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, {1, 2, 3}, {4, 5, 6}), Sign::Zero);
}

// Points on a line x = t*(1,1,1) rounded to doubles: naive evaluation gives noise, the exact sign is decided.
TEST(Orient3d, NearDegenerateAgreesWithPerturbationSymmetry) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    double t = u(rng);
    Vec3 d = a + t * (b - a) + (1 - t) * (c - a) * 0.5;  // nearly coplanar after rounding
    Sign s = orient3d(a, b, c, d);
    // Antisymmetry must hold exactly, whatever the sign.
    EXPECT_EQ(orient3d(b, a, c, d), -s);
    EXPECT_EQ(orient3d(a, c, b, d), -s);
    EXPECT_EQ(orient3d(d, a, b, c), -s);  // cyclic shift of 4 points flips sign
  }
}

TEST(Orient2d, TinyAndHugeCoordinatesGoExact) {
  EXPECT_EQ(orient2d(0, 0, 1e-300, 0, 0, 1e-300), Sign::Positive);
  EXPECT_EQ(orient2d(0, 0, 1e300, 0, 0, 1e300), Sign::Positive);
  EXPECT_EQ(orient2d(0, 0, 1, 1, 2, 2), Sign::Zero);
  // 0.1, 0.2, 0.3 are not exactly collinear as doubles in this arrangement: the exact path decides.
  Sign s = orient2d(0.1, 0.1, 0.2, 0.2, 0.3, 0.3);
  EXPECT_EQ(orient2d(0.2, 0.2, 0.1, 0.1, 0.3, 0.3), -s);
}

}  // namespace hexref::exact

namespace hexref::exact {
// Differences of 2^-400 make products of three underflow to 0: the permanent is 0 while the determinant is not.
TEST(Orient3d, TinyScaleIsNotTakenForZero) {
  const double s = 0x1p-400;
  EXPECT_EQ(orient3d({0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, s}), Sign::Positive);
  EXPECT_EQ(orient3d({0, 0, 0}, {0, s, 0}, {s, 0, 0}, {0, 0, s}), Sign::Negative);
}
}  // namespace hexref::exact
