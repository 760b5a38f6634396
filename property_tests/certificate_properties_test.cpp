// Properties of the hex certificate (exact/hex_validity.h) against an independent exact evaluation of det J
// (tests/support/exact_jacobian.h, from the shape functions' derivatives): whenever it says valid, det J is
// positive at every point of a 9x9x9 grid; whenever it says invalid, det J at its witness is <= 0; the cheap
// centre bound never proves a hex the certificate does not.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>

#include "exact/hex_validity.h"
#include "support/exact_jacobian.h"

namespace hexref::props {
namespace {

using Corners = std::array<Vec3, 8>;
using exact::HexValidity;

constexpr double kParam[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// A cube with each corner moved by up to `amplitude` per coordinate.
Corners perturbed_cube(std::mt19937_64& rng, double amplitude) {
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  Corners x;
  for (int c = 0; c < 8; ++c) x[c] = {kParam[c][0] + d(rng), kParam[c][1] + d(rng), kParam[c][2] + d(rng)};
  return x;
}

// The far face turned by `angle` about the cube's axis and tilted: the corners stay positive far beyond the
// angle where the inside inverts.
Corners twisted_cube(std::mt19937_64& rng, double angle) {
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  Corners x;
  for (int c = 0; c < 8; ++c) {
    const double u = kParam[c][0] - 0.5, v = kParam[c][1] - 0.5, w = kParam[c][2];
    const double a = w * angle;
    x[c] = {0.5 + std::cos(a) * u - std::sin(a) * v + d(rng), 0.5 + std::sin(a) * u + std::cos(a) * v + d(rng),
            w * (0.3 + 0.7 * std::fabs(d(rng)) * 20) + d(rng)};
  }
  return x;
}

// det J > 0 at every point of an n x n x n grid, exactly.
bool positive_on_grid(const Corners& x, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double u = double(i) / (n - 1), v = double(j) / (n - 1), w = double(k) / (n - 1);
        if (testing_support::exact_det_j(x, u, v, w) <= 0) return false;
      }
  return true;
}

void check_one(const Corners& x, int& valid, int& invalid) {
  const exact::HexCertificate c = exact::certify_hex(x);
  if (exact::centre_bound_proves_valid(x)) RC_ASSERT(c.validity == HexValidity::Valid);
  if (c.validity == HexValidity::Valid) {
    ++valid;
    RC_ASSERT(positive_on_grid(x, 9));
    RC_ASSERT(c.distortion > 0);
    RC_ASSERT(c.distortion <= 1 + 1e-12);
  } else if (c.validity != HexValidity::Degenerate) {
    ++invalid;
    RC_ASSERT(testing_support::exact_det_j(x, c.witness[0], c.witness[1], c.witness[2]) <= 0);
    RC_ASSERT((c.validity == HexValidity::InvalidCorner) == (c.corner >= 0));
  }
  RC_ASSERT(exact::hex_certified_valid(x) == (c.validity == HexValidity::Valid));
}

RC_GTEST_PROP(CertificateProperties, PerturbedCubesAgreeWithExactEvaluation, ()) {
  const auto seed = *rc::gen::arbitrary<uint64_t>();
  const double amplitude = *rc::gen::element(0.05, 0.2, 0.35, 0.5, 0.8);
  std::mt19937_64 rng(seed);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 12; ++i) check_one(perturbed_cube(rng, amplitude), valid, invalid);
  RC_TAG(amplitude);
  RC_LOG() << valid << " valid, " << invalid << " invalid\n";
}

RC_GTEST_PROP(CertificateProperties, TwistedCubesAgreeWithExactEvaluation, ()) {
  const auto seed = *rc::gen::arbitrary<uint64_t>();
  const double angle = *rc::gen::inRange(0, 180) * M_PI / 180;
  std::mt19937_64 rng(seed);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 12; ++i) check_one(twisted_cube(rng, angle), valid, invalid);
}

// The counterexample family: from the unit cube to issue 18's hex, which is invalid inside with corners positive.
RC_GTEST_PROP(CertificateProperties, BlendsTowardsTheCounterexampleAgree, ()) {
  const Corners bad = {{{-0.03, 0.35, -0.49}, {1.46, -0.45, 0.30}, {1.10, 0.67, 0.36}, {0.16, 1.82, 0.10},
                        {0.08, 0.00, 0.97}, {1.44, 0.01, 0.98}, {0.68, 1.24, 0.75}, {0.81, 0.83, 1.21}}};
  const double t = *rc::gen::inRange(0, 1 << 20) / double(1 << 20) * 1.2;
  Corners x;
  for (int c = 0; c < 8; ++c) x[c] = (1 - t) * Vec3{kParam[c][0], kParam[c][1], kParam[c][2]} + t * bad[c];
  int valid = 0, invalid = 0;
  check_one(x, valid, invalid);
}

}  // namespace
}  // namespace hexref::props
