// `hexref check`: the invariants of any linear hex mesh, whoever wrote it (the oracle). Runs the same pure
// checkers as the pipeline; with surfaces it also checks the regions, the interfaces' topology and the
// two-sided distance between interfaces and surfaces. The domain is a box when the mesh claims one (then folds,
// faces off the box and cavities are named), else the closed surface its boundary forms (spec/invariants.md).
// Findings carry a severity: I-UNREF (and I-CAVITY with allow_cavities) are warnings, failures only when strict.
// Arithmetic: as each checker states (exact orient3d for I-JAC, exact region and distance decisions for
// I-SIDE); distances reported are floating point.
#pragma once
#include <optional>
#include <vector>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "core/surface.h"
#include "input/load_input.h"
#include "quality/jacobian.h"

namespace hexref {

struct SurfaceExpectation {
  std::vector<SurfaceObject> objects;   // validated and oriented
  std::vector<int> nesting_depth;
  std::vector<int64_t> euler;
};

// The expectation from validated, oriented objects (input/load_input.h).
SurfaceExpectation surface_expectation(const LoadedInput& input);

struct CheckMeshOptions {
  double tolerance = 0;  // model units; 0 = the longest edge of an interface quad (the mesh's own resolution)
  // I-DIST's bound from the surfaces to the interfaces; 0 = twice the tolerance. The chords of a mesh of edge h
  // cut off surface tips and ridges narrower than h, so a surface vertex can lie farther from the interface
  // than any interface vertex lies from the surface (the acceptance of issue 4: tau one way, 2 tau the other).
  double surface_tolerance = 0;
  // The domain box the mesh claims (`hexref check --domain`); without it the bounding box is the domain when
  // the mesh claims one: hanging nodes (hexref's adaptive meshes), or a boundary that covers the box's 6 faces
  // or lies in them. In a claimed, covered box every other boundary face bounds a cavity (I-CAVITY).
  std::optional<Box3> domain;
  bool allow_cavities = false;  // I-CAVITY is then a warning (solids with voids, where the user says so)
  // Warnings (I-UNREF; I-CAVITY when allowed) fail only when strict. The library default is strict, as hexref's
  // own uses need (tet2hex, compare, the tests); `hexref check` is lenient unless --strict.
  bool strict = true;
};

struct CheckMeshResult {
  std::vector<InvariantReport> invariants;
  Box3 bounds;                          // the bounding box of the vertices the hexes use
  Box3 domain;                          // the domain box checked against (--domain, else the bounding box)
  bool box_domain = false;              // the mesh was checked as a mesh of `domain`
  bool strict = true;                   // as CheckMeshOptions::strict
  double tolerance = 0;                 // the tolerance used
  double surface_tolerance = 0;         // the bound used from the surfaces to the interfaces
  double max_distance_mesh_to_surface = 0, max_distance_surface_to_mesh = 0;
  HexCertificates certificates;         // I-JAC's, one per hex (empty when the ids were out of range)
  bool ok() const {  // no invariant fails (warnings fail only when strict)
    for (const auto& r : invariants)
      if (r.fails(strict)) return false;
    return true;
  }
  int64_t warnings() const {  // invariants that do not hold but are warnings
    int64_t n = 0;
    for (const auto& r : invariants) n += !r.ok() && r.severity == Severity::Warning;
    return n;
  }
};

CheckMeshResult check_mesh(const HexMesh& mesh, const SurfaceExpectation* surfaces, const CheckMeshOptions& options);

}  // namespace hexref
