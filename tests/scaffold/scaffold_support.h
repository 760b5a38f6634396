// Helpers for the scaffold tests: objects from generated surfaces, validated as `hexref mesh` does.
#pragma once
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "scaffold/build_scaffold.h"

namespace hexref::scaffold::testing {

inline std::vector<SurfaceObject> objects_of(const std::vector<SurfaceMesh>& meshes) {
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  for (size_t i = 0; i < meshes.size(); ++i) files.emplace_back("object" + std::to_string(i), meshes[i]);
  return prepare_objects(std::move(files)).objects;
}

// SCAFFOLD_TRACE=1 prints the builder's progress lines with elapsed seconds; SCAFFOLD_MAX_SITES=N overrides the
// site bound (for experiments).
inline ScaffoldOptions traced() {
  ScaffoldOptions o;
  if (const char* n = std::getenv("SCAFFOLD_MAX_SITES")) o.max_sites = std::atoi(n);
  if (std::getenv("SCAFFOLD_TRACE")) {
    const auto start = std::chrono::steady_clock::now();
    o.progress = [start](const std::string& line) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "[%7.2fs] %s\n", t, line.c_str());
    };
  }
  return o;
}

// A torus tilted by `angle` about the x axis, then moved to `at`.
inline SurfaceMesh tilted_torus(Vec3 at, double R, double r, int nu, int nv, double angle) {
  SurfaceMesh m = examples::torus({0, 0, 0}, R, r, nu, nv);
  for (Vec3& p : m.vertices) {
    const double y = p.y * std::cos(angle) - p.z * std::sin(angle), z = p.y * std::sin(angle) + p.z * std::cos(angle);
    p = Vec3{p.x, y, z} + at;
  }
  return m;
}

// Two coarse, thick, tilted tori side by side (the scaffold property test's hardest shapes).
inline std::vector<SurfaceObject> coarse_thick_tori() {
  return objects_of({tilted_torus({0.011, 0.017, 0.003}, 0.4, 0.18, 12, 7, 0.3),
                     tilted_torus({1.261, 0.017, 0.003}, 0.42, 0.17, 14, 8, 1.1)});
}

inline Box3 domain_of(const std::vector<SurfaceObject>& objects) { return cube_around(domain_from_margin(objects, 0.1)); }

}  // namespace hexref::scaffold::testing
