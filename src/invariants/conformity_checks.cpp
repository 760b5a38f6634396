#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "invariants/mesh_invariants.h"
#include "quality/hex_volume.h"

namespace hexref {

namespace {

using FaceKey = std::array<uint32_t, 4>;

FaceKey sorted_face(const Hex& h, int f) {
  FaceKey k;
  for (int i = 0; i < 4; ++i) k[i] = h[kHexFaces[f][i]];
  std::sort(k.begin(), k.end());
  return k;
}

bool on_domain_boundary(const HexMesh& mesh, const FaceKey& face, const Box3& domain) {
  for (int axis = 0; axis < 3; ++axis)
    for (double plane : {domain.lo[axis], domain.hi[axis]})
      if (std::all_of(face.begin(), face.end(), [&](uint32_t v) { return mesh.vertices[v][axis] == plane; })) return true;
  return false;
}

}  // namespace

InvariantReport check_conformity(const HexMesh& mesh, const Box3& domain) {
  InvariantReport r{"I-CONF", "faces are shared by two hexes, lie on the domain box, or are covered through hanging nodes", 0, 0, {}};
  // face -> (count, first hex)
  std::map<FaceKey, std::pair<int, int64_t>> faces;
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (int f = 0; f < 6; ++f) {
      auto& slot = faces[sorted_face(mesh.hexes[e], f)];
      if (slot.first++ == 0) slot.second = static_cast<int64_t>(e);
    }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_node;
  std::map<FaceKey, uint32_t> face_node;
  for (const HangingNode& h : mesh.hanging) {
    if (h.kind == 2) edge_node[{std::min(h.masters[0], h.masters[1]), std::max(h.masters[0], h.masters[1])}] = h.vertex;
    if (h.kind == 4) {
      FaceKey k{h.masters[0], h.masters[1], h.masters[2], h.masters[3]};
      std::sort(k.begin(), k.end());
      face_node[k] = h.vertex;
    }
  }
  std::set<FaceKey> covered;
  // A coarse face (a,b,c,d) with hanging centre m and edge nodes covers its 4 finer sub-faces.
  for (const auto& [key, slot] : faces) {
    if (slot.first != 1) continue;
    auto it = face_node.find(key);
    if (it == face_node.end()) continue;
    const Hex& h = mesh.hexes[slot.second];
    int f = 0;
    while (sorted_face(h, f) != key) ++f;
    std::array<uint32_t, 4> cyc;
    for (int i = 0; i < 4; ++i) cyc[i] = h[kHexFaces[f][i]];
    bool all = true;
    std::vector<FaceKey> subs;
    for (int i = 0; i < 4; ++i) {
      auto e1 = edge_node.find({std::min(cyc[i], cyc[(i + 1) % 4]), std::max(cyc[i], cyc[(i + 1) % 4])});
      auto e0 = edge_node.find({std::min(cyc[i], cyc[(i + 3) % 4]), std::max(cyc[i], cyc[(i + 3) % 4])});
      if (e1 == edge_node.end() || e0 == edge_node.end()) { all = false; break; }
      FaceKey sub{cyc[i], e1->second, it->second, e0->second};
      std::sort(sub.begin(), sub.end());
      auto s = faces.find(sub);
      if (s == faces.end() || s->second.first != 1) { all = false; break; }
      subs.push_back(sub);
    }
    if (!all) continue;
    covered.insert(key);
    for (const FaceKey& s : subs) covered.insert(s);
  }
  for (const auto& [key, slot] : faces) {
    ++r.checked;
    if (slot.first == 2 || covered.count(key)) continue;
    if (slot.first == 1 && on_domain_boundary(mesh, key, domain)) continue;
    r.add_violation(slot.second, "hex " + std::to_string(slot.second) + ": face (" + std::to_string(key[0]) + " " +
                                     std::to_string(key[1]) + " " + std::to_string(key[2]) + " " + std::to_string(key[3]) +
                                     ") is used by " + std::to_string(slot.first) + " hexes");
  }
  return r;
}

InvariantReport check_volume(const HexMesh& mesh, const Box3& domain, double relative_tolerance) {
  InvariantReport r{"I-VOL", "hex volumes sum to the domain volume", 0, 0, {}};
  double sum = 0;
  for (const Hex& h : mesh.hexes) sum += hex_volume(mesh.vertices, h);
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
