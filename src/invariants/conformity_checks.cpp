#include "core/parallel.h"

#include <algorithm>
#include <string>

#include "invariants/face_coverage.h"
#include "invariants/face_table.h"
#include "invariants/mesh_invariants.h"
#include "quality/hex_volume.h"

namespace hexref {

namespace {

using FaceKey = std::array<uint32_t, 4>;

bool on_domain_boundary(const HexMesh& mesh, const FaceKey& face, const Box3& domain) {
  for (int axis = 0; axis < 3; ++axis)
    for (double plane : {domain.lo[axis], domain.hi[axis]})
      if (std::all_of(face.begin(), face.end(), [&](uint32_t v) { return mesh.vertices[v][axis] == plane; })) return true;
  return false;
}

}  // namespace

InvariantReport check_conformity(const HexMesh& mesh, const Box3& domain) {
  InvariantReport r{"I-CONF", "faces are shared by two hexes, lie on the domain box, or are covered through hanging nodes", 0, 0, {}};
  const FaceTable faces(mesh);
  std::vector<bool> covered(faces.entries().size(), false);  // by the first entry of a group
  for (const FaceCover& c : covered_faces(mesh, faces)) {
    covered[c.coarse] = true;
    for (int i = 0; i < c.count; ++i) covered[c.fine[i]] = true;
  }
  faces.for_each_group([&](const FaceTable::Group& g) {
    ++r.checked;
    const FaceKey key = faces.key(g);
    if (g.size() == 2 || covered[g.begin]) return;
    if (g.size() == 1 && on_domain_boundary(mesh, key, domain)) return;
    const int64_t first = static_cast<int64_t>(faces.entries()[g.begin].hex());
    r.add_violation(first, "hex " + std::to_string(first) + ": face (" + std::to_string(key[0]) + " " +
                               std::to_string(key[1]) + " " + std::to_string(key[2]) + " " + std::to_string(key[3]) +
                               ") is used by " + std::to_string(g.size()) + " hexes");
  });
  return r;
}

InvariantReport check_volume(const HexMesh& mesh, const Box3& domain, double relative_tolerance) {
  InvariantReport r{"I-VOL", "hex volumes sum to the domain volume", 0, 0, {}};
  // Volumes in parallel, summed in hex order: the floating sum does not depend on the thread count.
  std::vector<double> volume(mesh.hexes.size());
  parallel_for(IndexRange(0, mesh.hexes.size(), 2048), [&](const IndexRange& b) {
    for (size_t e = b.begin(); e != b.end(); ++e) volume[e] = hex_volume(mesh.vertices, mesh.hexes[e]);
  });
  double sum = 0;
  for (double v : volume) sum += v;
  r.checked = static_cast<int64_t>(mesh.hexes.size());
  const Vec3 s = domain.size();
  const double expected = s.x * s.y * s.z;
  if (std::abs(sum - expected) > relative_tolerance * expected) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "sum %.17g, domain %.17g", sum, expected);
    r.add_violation(-1, buf);
  }
  return r;
}

}  // namespace hexref
