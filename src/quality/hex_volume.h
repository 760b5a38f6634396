// Volume of a tri-linear hexahedron: the integral of det J over the parameter cube, evaluated by 2x2x2
// Gauss quadrature, which is exact in real arithmetic for det J (degree <= 2 in each parameter).
// Arithmetic: floating point (a measurement).
#pragma once
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

double trilinear_volume(const std::array<Vec3, 8>& x);
double hex_volume(const std::vector<Vec3>& vertices, const Hex& hex);

}  // namespace hexref
