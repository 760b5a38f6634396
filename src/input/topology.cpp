#include "input/topology.h"

#include <algorithm>

#include "exact/signed_volume.h"
#include "input/edge_table.h"

namespace hexref {

ObjectTopology compute_topology(const SurfaceMesh& mesh) {
  ObjectTopology topo;
  std::vector<bool> used(mesh.vertices.size(), false);
  bool first = true;
  for (const Tri& t : mesh.triangles)
    for (uint32_t v : t) {
      if (used[v]) continue;
      used[v] = true;
      ++topo.vertices;
      const Vec3& p = mesh.vertices[v];
      if (first) topo.bbox = {p, p};
      first = false;
      for (int k = 0; k < 3; ++k) {
        topo.bbox.lo[k] = std::min(topo.bbox.lo[k], p[k]);
        topo.bbox.hi[k] = std::max(topo.bbox.hi[k], p[k]);
      }
    }
  topo.edges = static_cast<int64_t>(build_edge_table(mesh).edge_count());
  topo.triangles = static_cast<int64_t>(mesh.triangles.size());
  topo.euler = topo.vertices - topo.edges + topo.triangles;
  topo.genus = (2 - topo.euler) / 2;
  topo.signed_volume_exact = exact_signed_volume(mesh);
  topo.signed_volume = topo.signed_volume_exact.get_d();
  return topo;
}

}  // namespace hexref
