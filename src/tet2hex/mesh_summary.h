// The measurements `hexref compare` prints side by side and the goldens record: counts, per-region volumes
// against the exact polyhedral volumes, the oracle's invariants and distances (check_mesh), scaled Jacobians.
// Exact region volume: object k's exact signed volume minus its children's; exterior: the mesh's bounding box
// minus the top-level objects (the objects' volumes are exact rationals rounded to double; the subtraction is
// floating point). Mesh region volume: sum of tri-linear hex volumes (Gauss 2x2x2, floating point).
#pragma once
#include <vector>

#include "core/hex_mesh.h"
#include "input/load_input.h"
#include "invariants/check_mesh.h"
#include "quality/jacobian.h"

namespace hexref {

struct RegionVolumeRow {
  int region = 0;
  double mesh = 0;
  double exact = 0;  // NaN when no surfaces were given
};

struct MeshSummary {
  size_t hexes = 0, vertices = 0, hanging = 0;
  std::vector<RegionVolumeRow> regions;  // one per region present in the mesh or the input (0..objects)
  JacobianSummary jacobians;
  CheckMeshResult check;
};

// surfaces may be null (then no exact volumes, no interface checks).
MeshSummary summarize_mesh(const HexMesh& mesh, const LoadedInput* surfaces);

// The parent region of each object (0 exterior, j+1 object j), from the nesting of validated objects.
std::vector<int> parent_regions(const LoadedInput& input, const Box3& domain);

}  // namespace hexref
