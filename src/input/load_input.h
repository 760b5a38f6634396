// Paper steps S2-S7 end to end, for surfaces already read from files:
//   components -> validate_structure -> validate_intersections -> orient -> canonical form -> topology.
// Intersections are validated BEFORE orientation because orientation's nesting depth and global sign
// assume disjoint embedded surfaces (validate_intersections orients its own copies consistently).
// Arithmetic: see the headers of the steps; every decision is exact.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/surface.h"
#include "input/orient.h"
#include "input/topology.h"
#include "input/validate.h"

namespace hexref {

struct ObjectInfo {
  ObjectTopology topology;         // after orientation (signed volume > 0)
  OrientationReport orientation;   // includes the nesting depth
};

struct LoadedInput {
  std::vector<SurfaceObject> objects;  // all files' components, in file order then component order
  std::vector<ObjectInfo> info;        // one per object
  ValidationReport validation;
  int64_t triangles_flipped_for_consistency = 0;  // summed over objects
  int64_t objects_flipped_globally = 0;
};

// Each pair is (file name for messages, surface read from it). Throws EmptyInput for a file without
// triangles, and the validation errors of validate.h.
LoadedInput prepare_objects(std::vector<std::pair<std::string, SurfaceMesh>> files);

}  // namespace hexref
