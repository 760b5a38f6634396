// Per-object summary reported for every input object (paper S2: genus is arbitrary but reported).
// Arithmetic: integer counts; the bounding box is made of input doubles (exact); the signed volume is the
// exact rational of exact/signed_volume.h.
#pragma once
#include <gmpxx.h>

#include <cstdint>

#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

struct ObjectTopology {
  int64_t vertices = 0;   // referenced by at least one triangle
  int64_t edges = 0;
  int64_t triangles = 0;
  int64_t euler = 0;      // chi = V - E + F
  int64_t genus = 0;      // (2 - chi) / 2, meaningful for a closed orientable connected surface
  Box3 bbox;
  mpq_class signed_volume_exact;
  double signed_volume = 0;  // the exact value converted, for reports
};

ObjectTopology compute_topology(const SurfaceMesh& mesh);

}  // namespace hexref
