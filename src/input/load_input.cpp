#include "input/load_input.h"

#include "core/error.h"
#include "input/components.h"

namespace hexref {

LoadedInput prepare_objects(std::vector<std::pair<std::string, SurfaceMesh>> files) {
  LoadedInput in;
  for (auto& [file, mesh] : files) {
    if (mesh.triangles.empty()) throw Error(ErrorKind::EmptyInput, file + ": no triangles", file);
    for (SurfaceObject& o : split_components(file, mesh)) in.objects.push_back(std::move(o));
    mesh = {};  // free as we go
  }
  validate_structure(in.objects, in.validation);
  validate_intersections(in.objects, in.validation);
  const std::vector<OrientationReport> orientation = orient_objects(in.objects);
  for (SurfaceObject& o : in.objects) canonicalise(o);
  for (size_t i = 0; i < in.objects.size(); ++i) {
    in.info.push_back({compute_topology(in.objects[i].mesh), orientation[i]});
    in.triangles_flipped_for_consistency += orientation[i].triangles_flipped_for_consistency;
    in.objects_flipped_globally += orientation[i].flipped_globally ? 1 : 0;
  }
  return in;
}

}  // namespace hexref
