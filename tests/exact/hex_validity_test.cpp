#include "exact/hex_validity.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <random>

#include "support/exact_jacobian.h"

namespace hexref::exact {
namespace {

using Corners = std::array<Vec3, 8>;

const Corners kUnitCube = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
// Every corner determinant positive, Verdict scaled Jacobian +0.058, det J < 0 on edge 7-6 (issue 18).
const Corners kCounterexample = {{{-0.03, 0.35, -0.49},
                                  {1.46, -0.45, 0.30},
                                  {1.10, 0.67, 0.36},
                                  {0.16, 1.82, 0.10},
                                  {0.08, 0.00, 0.97},
                                  {1.44, 0.01, 0.98},
                                  {0.68, 1.24, 0.75},
                                  {0.81, 0.83, 1.21}}};

// x(u,v,w) = (u, (k u - 1) v, (k u - 1) w): trilinear, det J = (k u - 1)^2 >= 0, zero on the plane u = 1/k,
// corners positive.
Corners touching_zero_plane(double k) {
  Corners x;
  for (int c = 0; c < 8; ++c) {
    const double u = kUnitCube[c].x, v = kUnitCube[c].y, w = kUnitCube[c].z;
    x[c] = {u, (k * u - 1) * v, (k * u - 1) * w};
  }
  return x;
}

Corners affine_image(const Corners& x, const double m[3][3], Vec3 t) {
  Corners y;
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 3; ++i) y[c][i] = m[i][0] * x[c].x + m[i][1] * x[c].y + m[i][2] * x[c].z + t[i];
  return y;
}

TEST(HexValidity, CounterexampleIsInvalidInsideWithAnExactWitness) {
  for (int c = 0; c < 8; ++c) EXPECT_GT(testing_support::exact_det_j(kCounterexample, kUnitCube[c].x, kUnitCube[c].y, kUnitCube[c].z), 0);
  const HexCertificate cert = certify_hex(kCounterexample);
  EXPECT_EQ(cert.validity, HexValidity::InvalidInterior);
  EXPECT_EQ(cert.corner, -1);
  const mpq_class det = testing_support::exact_det_j(kCounterexample, cert.witness[0], cert.witness[1], cert.witness[2]);
  EXPECT_LE(det, 0) << cert.witness[0] << " " << cert.witness[1] << " " << cert.witness[2];
  EXPECT_EQ(cert.witness_det, det.get_d());
  EXPECT_LE(cert.distortion, 0);
  EXPECT_FALSE(hex_certified_valid(kCounterexample));
}

TEST(HexValidity, UnitCubeAndItsAffineImagesAreValidWithDistortionOne) {
  const HexCertificate cube = certify_hex(kUnitCube);
  EXPECT_EQ(cube.validity, HexValidity::Valid);
  EXPECT_NEAR(cube.distortion, 1, 1e-9);
  EXPECT_EQ(cube.cubes, 1);
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    double m[3][3];
    for (auto& row : m)
      for (double& e : row) e = d(rng);
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (std::fabs(det) < 1e-3) continue;
    if (det < 0) std::swap(m[0], m[1]);  // orientation-preserving
    const Corners y = affine_image(kUnitCube, m, {d(rng) * 1e3, d(rng), d(rng) * 1e-3});
    const HexCertificate cert = certify_hex(y);
    EXPECT_EQ(cert.validity, HexValidity::Valid) << trial;
    EXPECT_NEAR(cert.distortion, 1, 1e-6) << trial;
    EXPECT_TRUE(hex_certified_valid(y));
  }
}

TEST(HexValidity, SmallPerturbationsOfACubeAreValid) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  for (int trial = 0; trial < 500; ++trial) {
    Corners x = kUnitCube;
    for (Vec3& p : x) p = p + Vec3{d(rng), d(rng), d(rng)};
    EXPECT_EQ(certify_hex(x).validity, HexValidity::Valid) << trial;
  }
}

TEST(HexValidity, AZeroVolumeCornerIsInvalidAtThatCorner) {
  Corners x = kUnitCube;
  x[4] = {0.3, 0.2, 0};  // in the plane of corners 0, 1, 3: corner 0's determinant is exactly 0
  const HexCertificate cert = certify_hex(x);
  EXPECT_EQ(cert.validity, HexValidity::InvalidCorner);
  EXPECT_EQ(cert.corner, 0);
  EXPECT_EQ(cert.witness_det, 0);
  EXPECT_EQ(cert.witness, (std::array<double, 3>{0, 0, 0}));
  x = kUnitCube;
  x[6] = {0.5, 0.5, 0.5};  // corner 6 pushed through the plane of 5, 7, 2
  EXPECT_EQ(certify_hex(x).validity, HexValidity::InvalidCorner);
}

TEST(HexValidity, ATouchingZeroIsNeverValid) {
  // Zero on u = 1/2 (dyadic): a sub-cube corner lands on it, det J = 0 there exactly.
  const HexCertificate dyadic = certify_hex(touching_zero_plane(2));
  EXPECT_EQ(dyadic.validity, HexValidity::InvalidInterior);
  EXPECT_EQ(dyadic.witness[0], 0.5);
  EXPECT_EQ(dyadic.witness_det, 0);
  // Zero on u = 1/3: no dyadic point reaches it, the subdivision bound does.
  const HexCertificate third = certify_hex(touching_zero_plane(3));
  EXPECT_EQ(third.validity, HexValidity::Degenerate);
  EXPECT_FALSE(hex_certified_valid(touching_zero_plane(3)));
  // Pushed across it: the u = 0 end's w-edges lengthened, det J < 0 between u = 1/3 and u = 1.01/3.01.
  Corners crossed = touching_zero_plane(3);
  for (int c : {4, 7}) crossed[c].z -= 0.01;
  EXPECT_EQ(certify_hex(crossed).validity, HexValidity::InvalidInterior);
}

TEST(HexValidity, BernsteinCoefficientsAverageToTheVolume) {
  Corners x = kUnitCube;
  x[6] = {1.3, 1.2, 1.4};
  const auto b = jacobian_bernstein_coefficients(x);
  double mean = 0;
  for (double c : b) mean += c / 27;
  // The volume of this hex by the exact integral of det J (Gauss 3x3x3 integrates the triquadratic exactly).
  const double g[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)}, wgt[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double volume = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        volume += wgt[i] * wgt[j] * wgt[k] * testing_support::exact_det_j(x, g[i], g[j], g[k]).get_d();
  EXPECT_NEAR(mean, volume, 1e-12);
}

TEST(HexValidity, NonFiniteCornersAreDegenerateNotValid) {
  Corners x = kUnitCube;
  x[3].y = NAN;
  EXPECT_EQ(certify_hex(x).validity, HexValidity::Degenerate);
  x[3].y = INFINITY;
  EXPECT_FALSE(hex_certified_valid(x));
}

TEST(HexValidity, TinyAndHugeScalesAreDecidedExactly) {
  for (double scale : {0x1p-400, 0x1p-300, 0x1p+300, 0x1p+400}) {
    Corners cube = kUnitCube, bad = kCounterexample;
    for (Vec3& p : cube) p = scale * p;
    for (Vec3& p : bad) p = scale * p;
    EXPECT_EQ(certify_hex(cube).validity, HexValidity::Valid) << scale;
    const HexCertificate cert = certify_hex(bad);
    EXPECT_EQ(cert.validity, HexValidity::InvalidInterior) << scale;
    EXPECT_TRUE(cert.exact_fallback) << scale;
  }
}

// The centre bound (the gates' first step) only ever proves: every parallelepiped, most mild twists; never the
// counterexample, a touching zero, a non-finite corner or a scale outside its range (the coefficients decide).
TEST(HexValidity, TheCentreBoundProvesParallelepipedsAndNeverAnInvalidHex) {
  EXPECT_TRUE(centre_bound_proves_valid(kUnitCube));
  const double shear[3][3] = {{1, 0.9, 0.7}, {0, 0.05, 0.6}, {0, 0, 1e-3}};  // scaled Jacobian about 1e-3
  EXPECT_TRUE(centre_bound_proves_valid(affine_image(kUnitCube, shear, {1e3, -2, 5})));
  EXPECT_FALSE(centre_bound_proves_valid(kCounterexample));
  EXPECT_FALSE(centre_bound_proves_valid(touching_zero_plane(2)));
  EXPECT_FALSE(centre_bound_proves_valid(touching_zero_plane(3)));
  Corners x = kUnitCube;
  x[3].y = NAN;
  EXPECT_FALSE(centre_bound_proves_valid(x));
  for (double scale : {0x1p-400, 0x1p+400}) {
    Corners cube = kUnitCube;
    for (Vec3& p : cube) p = scale * p;
    EXPECT_FALSE(centre_bound_proves_valid(cube)) << scale;
    EXPECT_TRUE(hex_certified_valid(cube)) << scale;
  }
  // A parallelepiped flat below the margin (w-edge (1, 1, 2^-60): det 2^-60 of its edges' coordinates, the
  // margin is 2^-40): not proved by the bound, but valid, which the coefficients' path finds exactly.
  const double flat[3][3] = {{1, 0, 1}, {0, 1, 1}, {0, 0, 0x1p-60}};
  const Corners thin = affine_image(kUnitCube, flat, {0, 0, 0});
  EXPECT_FALSE(centre_bound_proves_valid(thin));
  EXPECT_TRUE(hex_certified_valid(thin));
  // Mild twists of the cube are proved; the bound is sufficient, so each proof must agree with the certificate.
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> d(-0.08, 0.08);
  int proved = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Corners y = kUnitCube;
    for (Vec3& p : y) p = p + Vec3{d(rng), d(rng), d(rng)};
    if (!centre_bound_proves_valid(y)) continue;
    ++proved;
    EXPECT_EQ(certify_hex(y).validity, HexValidity::Valid) << trial;
  }
  EXPECT_GT(proved, 450);
}

}  // namespace
}  // namespace hexref::exact
