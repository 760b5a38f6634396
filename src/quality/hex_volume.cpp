#include "quality/hex_volume.h"

#include <cmath>

namespace hexref {

double trilinear_volume(const std::array<Vec3, 8>& x) {
  static const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double volume = 0;
  for (double w : g)
    for (double v : g)
      for (double u : g) {
        // Derivatives of the tri-linear map in VTK order.
        const Vec3 du = (1 - v) * (1 - w) * (x[1] - x[0]) + v * (1 - w) * (x[2] - x[3]) + (1 - v) * w * (x[5] - x[4]) +
                        v * w * (x[6] - x[7]);
        const Vec3 dv = (1 - u) * (1 - w) * (x[3] - x[0]) + u * (1 - w) * (x[2] - x[1]) + (1 - u) * w * (x[7] - x[4]) +
                        u * w * (x[6] - x[5]);
        const Vec3 dw = (1 - u) * (1 - v) * (x[4] - x[0]) + u * (1 - v) * (x[5] - x[1]) + u * v * (x[6] - x[2]) +
                        (1 - u) * v * (x[7] - x[3]);
        volume += dot(du, cross(dv, dw)) / 8;
      }
  return volume;
}

double hex_volume(const std::vector<Vec3>& vertices, const Hex& hex) {
  std::array<Vec3, 8> x;
  for (int i = 0; i < 8; ++i) x[i] = vertices[hex[i]];
  return trilinear_volume(x);
}

}  // namespace hexref
