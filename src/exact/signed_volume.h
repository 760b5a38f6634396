// Signed volume of a closed triangle surface: sum over triangles of det[a, b, c] / 6 (divergence theorem
// against the origin). Positive when the triangles are oriented with outward normals.
//
// Arithmetic: exact, in GMP rationals (every double is a rational); the double version is the exact
// value converted once (mpq_get_d: truncated towards zero), for reports only, never for decisions.
#pragma once
#include <gmpxx.h>

#include "core/surface.h"

namespace hexref {

mpq_class exact_signed_volume(const SurfaceMesh& mesh);
double signed_volume(const SurfaceMesh& mesh);

}  // namespace hexref
