// The oracle: the invariants of any linear hex mesh, whoever made it (spec/invariants.md), the same checks and the
// same JSON report as `hexref check --json` (spec/report.md). Exact predicates decide (orientation, regions,
// distances within a bound); the distances reported are floating point.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexref/types.h"

namespace hexref::api {

struct CheckOptions {
  double tolerance = 0;          // model units: interface vertices within it of the surfaces; 0: the longest interface edge
  double surface_tolerance = 0;  // model units: surface vertices within it of the interfaces; 0: twice the tolerance
  std::optional<std::array<Point, 2>> domain;  // {lo, hi}: the box the mesh must fill; none: its bounding box when claimed
  bool allow_cavities = false;   // interior voids of a box domain (I-CAVITY) are a warning, not a failure
  bool strict = false;           // warnings (I-UNREF; I-CAVITY when allowed) are failures
  std::string name = "mesh";     // the report's mesh.file
};

struct InvariantVerdict {
  std::string id;           // "I-JAC", "I-CONF", ... (spec/invariants.md)
  std::string description;
  std::string severity;     // "error" | "warning"
  bool ok = true;           // no violation
  bool fails = false;       // it counts against the mesh (an error, or a warning when strict)
  std::int64_t checked = 0, violations = 0;
};

struct CheckReport {
  bool ok = false;  // no invariant fails
  std::vector<InvariantVerdict> invariants;
  std::string json;  // the report of `hexref check --json`, byte for byte
};

// surfaces: the input the mesh claims to conform to (validated and oriented first: bad surfaces throw Error), or
// none. A mesh whose hexes name vertices that do not exist is reported (I-HEX8), not thrown; indices outside
// [0, 2^32) throw Error("garbage").
HEXREF_API CheckReport check(const HexMesh& mesh, const std::vector<Surface>& surfaces = {},
                             const CheckOptions& options = {});

// Two hex meshes of the same input side by side (the report of `hexref compare --json`): counts, region volumes
// against the exact polyhedral volumes (with surfaces), both meshes' invariants, scaled Jacobians. ok: both pass.
struct CompareReport {
  bool ok = false;
  std::string json;
};
HEXREF_API CompareReport compare(const HexMesh& a, const HexMesh& b, const std::vector<Surface>& surfaces = {},
                                 const std::string& name_a = "a", const std::string& name_b = "b");

}  // namespace hexref::api
