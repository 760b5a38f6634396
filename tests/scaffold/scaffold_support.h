// Helpers for the scaffold tests: objects from generated surfaces, validated as `hexref mesh` does.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "input/domain.h"
#include "input/load_input.h"

namespace hexref::scaffold::testing {

inline std::vector<SurfaceObject> objects_of(const std::vector<SurfaceMesh>& meshes) {
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  for (size_t i = 0; i < meshes.size(); ++i) files.emplace_back("object" + std::to_string(i), meshes[i]);
  return prepare_objects(std::move(files)).objects;
}

inline Box3 domain_of(const std::vector<SurfaceObject>& objects) { return cube_around(domain_from_margin(objects, 0.1)); }

}  // namespace hexref::scaffold::testing
