// `hexref check`: the invariants of any linear hex mesh, whoever wrote it (the oracle). Runs the same pure
// checkers as the pipeline; with surfaces it also checks the regions, the interfaces' topology and the
// two-sided distance between interfaces and surfaces.
// Arithmetic: as each checker states (exact orient3d for I-JAC, exact region and distance decisions for
// I-SIDE); distances reported are floating point.
#pragma once
#include <vector>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "core/surface.h"

namespace hexref {

struct SurfaceExpectation {
  std::vector<SurfaceObject> objects;   // validated and oriented
  std::vector<int> nesting_depth;
  std::vector<int64_t> euler;
};

struct CheckMeshOptions {
  double tolerance = 0;  // model units; 0 = the longest edge of an interface quad (the mesh's own resolution)
  // I-DIST's bound from the surfaces to the interfaces; 0 = twice the tolerance. The chords of a mesh of edge h
  // cut off surface tips and ridges narrower than h, so a surface vertex can lie farther from the interface
  // than any interface vertex lies from the surface (the acceptance of issue 4: tau one way, 2 tau the other).
  double surface_tolerance = 0;
};

struct CheckMeshResult {
  std::vector<InvariantReport> invariants;
  Box3 bounds;                          // the mesh's bounding box, taken as the domain
  double tolerance = 0;                 // the tolerance used
  double surface_tolerance = 0;         // the bound used from the surfaces to the interfaces
  double max_distance_mesh_to_surface = 0, max_distance_surface_to_mesh = 0;
  bool ok() const {
    for (const auto& r : invariants)
      if (!r.ok()) return false;
    return true;
  }
};

CheckMeshResult check_mesh(const HexMesh& mesh, const SurfaceExpectation* surfaces, const CheckMeshOptions& options);

}  // namespace hexref
