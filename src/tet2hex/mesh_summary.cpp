#include "tet2hex/mesh_summary.h"

#include <algorithm>
#include <cmath>

#include "octree/surface_index.h"
#include "quality/hex_volume.h"

namespace hexref {

std::vector<int> parent_regions(const LoadedInput& input, const Box3& domain) {
  std::vector<int> nesting;
  for (const auto& info : input.info) nesting.push_back(info.orientation.nesting_depth);
  const SurfaceIndex index(input.objects, nesting, domain, 4);
  std::vector<int> parent;
  for (int k = 0; k < index.objects(); ++k) parent.push_back(index.parent_region(k + 1));
  return parent;
}

MeshSummary summarize_mesh(const HexMesh& mesh, const LoadedInput* surfaces) {
  MeshSummary s;
  s.hexes = mesh.hexes.size();
  s.vertices = mesh.vertices.size();
  s.hanging = mesh.hanging.size();
  const SurfaceExpectation expectation = surfaces ? surface_expectation(*surfaces) : SurfaceExpectation{};
  s.check = check_mesh(mesh, surfaces ? &expectation : nullptr, {});
  s.jacobians = summarize_jacobians(mesh);
  int regions = surfaces ? static_cast<int>(surfaces->objects.size()) + 1 : 1;
  for (int32_t r : mesh.region) regions = std::max(regions, r + 1);
  s.regions.resize(regions);
  for (int r = 0; r < regions; ++r) {
    s.regions[r].region = r;
    s.regions[r].exact = surfaces ? 0 : NAN;
  }
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    const int r = mesh.region.empty() ? 0 : mesh.region[e];
    if (r >= 0) s.regions[r].mesh += hex_volume(mesh.vertices, mesh.hexes[e]);
  }
  if (surfaces) {
    const Box3& b = s.check.bounds;
    const Vec3 size = b.size();
    s.regions[0].exact = size.x * size.y * size.z;
    Box3 domain = b;
    for (const auto& o : surfaces->objects)
      for (const Vec3& p : o.mesh.vertices)
        for (int i = 0; i < 3; ++i) {
          domain.lo[i] = std::min(domain.lo[i], p[i]);
          domain.hi[i] = std::max(domain.hi[i], p[i]);
        }
    const std::vector<int> parent = parent_regions(*surfaces, domain);
    for (size_t k = 0; k < surfaces->objects.size(); ++k) {
      const double v = surfaces->info[k].topology.signed_volume;
      s.regions[k + 1].exact += v;
      s.regions[parent[k]].exact -= v;
    }
  }
  return s;
}

}  // namespace hexref
