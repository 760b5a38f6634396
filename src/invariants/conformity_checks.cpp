#include "core/parallel.h"

#include <algorithm>
#include <iterator>
#include <string>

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
  // Hanging-node constraints as sorted (key, vertex) lists; a repeated key keeps its last node, as a map would.
  using EdgeNode = std::pair<std::pair<uint32_t, uint32_t>, uint32_t>;
  using FaceNode = std::pair<FaceKey, uint32_t>;
  std::vector<EdgeNode> edge_node;
  std::vector<FaceNode> face_node;
  for (const HangingNode& h : mesh.hanging) {
    if (h.kind == 2) edge_node.push_back({{std::min(h.masters[0], h.masters[1]), std::max(h.masters[0], h.masters[1])}, h.vertex});
    if (h.kind == 4) {
      FaceKey k{h.masters[0], h.masters[1], h.masters[2], h.masters[3]};
      std::sort(k.begin(), k.end());
      face_node.push_back({k, h.vertex});
    }
  }
  auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
  std::stable_sort(edge_node.begin(), edge_node.end(), by_key);
  std::stable_sort(face_node.begin(), face_node.end(), by_key);
  auto lookup = [&](const auto& list, const auto& key, uint32_t& out) {
    auto it = std::upper_bound(list.begin(), list.end(), key, [](const auto& k, const auto& x) { return k < x.first; });
    if (it == list.begin() || std::prev(it)->first != key) return false;
    out = std::prev(it)->second;
    return true;
  };
  std::vector<bool> covered(faces.entries().size(), false);  // by the first entry of a group
  // A coarse face (a,b,c,d) with hanging centre m and edge nodes covers its 4 finer sub-faces.
  faces.for_each_group([&](const FaceTable::Group& g) {
    if (g.size() != 1) return;
    uint32_t centre;
    if (!lookup(face_node, faces.key(g), centre)) return;
    const std::array<uint32_t, 4> cyc = FaceTable::cyclic(mesh, faces.entries()[g.begin]);
    std::array<uint32_t, 4> subs;
    for (int i = 0; i < 4; ++i) {
      uint32_t e1, e0;
      if (!lookup(edge_node, std::make_pair(std::min(cyc[i], cyc[(i + 1) % 4]), std::max(cyc[i], cyc[(i + 1) % 4])), e1) ||
          !lookup(edge_node, std::make_pair(std::min(cyc[i], cyc[(i + 3) % 4]), std::max(cyc[i], cyc[(i + 3) % 4])), e0))
        return;
      FaceKey sub{cyc[i], e1, centre, e0};
      std::sort(sub.begin(), sub.end());
      const FaceTable::Group s = faces.find(sub);
      if (s.size() != 1) return;
      subs[i] = s.begin;
    }
    covered[g.begin] = true;
    for (uint32_t s : subs) covered[s] = true;
  });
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
