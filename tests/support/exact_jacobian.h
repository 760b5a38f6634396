// det J of a trilinear hex at a parameter point, exactly (GMP rationals), for tests. Written from the shape
// functions' derivatives, independently of exact/hex_validity.cpp's grid and Bernstein code.
#pragma once
#include <gmpxx.h>

#include <array>

#include "core/vec3.h"

namespace hexref::testing_support {

inline mpq_class exact_det_j(const std::array<Vec3, 8>& x, double u, double v, double w) {
  static constexpr int kParam[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const mpq_class t[3] = {mpq_class(u), mpq_class(v), mpq_class(w)};
  mpq_class j[3][3];  // j[coordinate][parameter]
  for (int c = 0; c < 8; ++c) {
    mpq_class factor[3], derivative[3];
    for (int a = 0; a < 3; ++a) {
      factor[a] = kParam[c][a] ? t[a] : 1 - t[a];  // N_c = factor[0] factor[1] factor[2]
      derivative[a] = kParam[c][a] ? 1 : -1;
    }
    for (int a = 0; a < 3; ++a) {
      const mpq_class dn = derivative[a] * factor[(a + 1) % 3] * factor[(a + 2) % 3];
      for (int i = 0; i < 3; ++i) j[i][a] += dn * mpq_class(x[c][i]);
    }
  }
  return j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
         j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
}

}  // namespace hexref::testing_support
