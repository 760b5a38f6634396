#include <algorithm>
#include <map>
#include <numeric>
#include <string>

#include "invariants/mesh_invariants.h"

namespace hexref {

namespace {

struct Quad {
  std::array<uint32_t, 4> v;
};

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

InterfaceTopology analyse(int object, const std::vector<Quad>& quads, InvariantReport& r) {
  InterfaceTopology t;
  t.object = object;
  t.faces = static_cast<int64_t>(quads.size());
  std::map<std::pair<uint32_t, uint32_t>, std::vector<int>> edges;
  std::map<uint32_t, std::vector<int>> around;
  for (size_t q = 0; q < quads.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      const uint32_t a = quads[q].v[i], b = quads[q].v[(i + 1) % 4];
      edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(q));
      around[a].push_back(static_cast<int>(q));
    }
  t.vertices = static_cast<int64_t>(around.size());
  t.edges = static_cast<int64_t>(edges.size());
  t.euler = t.vertices - t.edges + t.faces;
  std::vector<int> parent(quads.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [e, fs] : edges) {
    if (fs.size() != 2) {
      t.manifold = false;
      r.add_violation(object, "object " + std::to_string(object + 1) + ": interface edge (" + std::to_string(e.first) + ", " +
                                  std::to_string(e.second) + ") has " + std::to_string(fs.size()) + " quads");
    }
    for (size_t i = 1; i < fs.size(); ++i) parent[find(parent, fs[i])] = find(parent, fs[0]);
  }
  // Vertex manifoldness: the quads around a vertex must form one fan (connected through edges at the vertex).
  for (const auto& [v, fs] : around) {
    std::map<int, int> local;
    for (size_t i = 0; i < fs.size(); ++i) local[fs[i]] = static_cast<int>(i);
    std::vector<int> p(fs.size());
    std::iota(p.begin(), p.end(), 0);
    for (int q : fs)
      for (int i = 0; i < 4; ++i) {
        const uint32_t a = quads[q].v[i], b = quads[q].v[(i + 1) % 4];
        if (a != v && b != v) continue;
        const uint32_t other = a == v ? b : a;
        for (int g : edges[{std::min(v, other), std::max(v, other)}]) p[find(p, local[g])] = find(p, local[q]);
      }
    int roots = 0;
    for (size_t i = 0; i < p.size(); ++i) roots += find(p, static_cast<int>(i)) == static_cast<int>(i);
    if (roots != 1) {
      t.manifold = false;
      r.add_violation(object, "object " + std::to_string(object + 1) + ": interface vertex " + std::to_string(v) +
                                  " joins " + std::to_string(roots) + " separate fans");
    }
  }
  for (size_t i = 0; i < parent.size(); ++i) t.components += find(parent, static_cast<int>(i)) == static_cast<int>(i);
  return t;
}

}  // namespace

InvariantReport check_interfaces(const HexMesh& mesh, const std::vector<int>& parent_region,
                                 const std::vector<int64_t>& expected_euler, std::vector<InterfaceTopology>& topology) {
  InvariantReport r{"I-IFACE", "each object's interface is a closed 2-manifold with the input's Euler characteristic", 0, 0, {}};
  const int objects = static_cast<int>(parent_region.size());
  std::map<std::array<uint32_t, 4>, std::pair<int64_t, int64_t>> owner;  // sorted face -> hexes
  std::map<std::array<uint32_t, 4>, std::array<uint32_t, 4>> cyclic;
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (int f = 0; f < 6; ++f) {
      std::array<uint32_t, 4> c, k;
      for (int i = 0; i < 4; ++i) c[i] = mesh.hexes[e][kHexFaces[f][i]];
      k = c;
      std::sort(k.begin(), k.end());
      auto [it, fresh] = owner.emplace(k, std::make_pair(static_cast<int64_t>(e), int64_t(-1)));
      if (fresh) cyclic[k] = c;
      else it->second.second = static_cast<int64_t>(e);
    }
  std::vector<std::vector<Quad>> quads(objects);
  for (const auto& [k, hexes] : owner) {
    if (hexes.second < 0) continue;
    const int a = mesh.region[hexes.first], b = mesh.region[hexes.second];
    if (a == b) continue;
    for (int obj = 0; obj < objects; ++obj) {
      const int inner = obj + 1, outer = parent_region[obj];
      if ((a == inner && b == outer) || (b == inner && a == outer)) quads[obj].push_back({cyclic[k]});
    }
  }
  topology.clear();
  for (int obj = 0; obj < objects; ++obj) {
    ++r.checked;
    InterfaceTopology t = analyse(obj, quads[obj], r);
    if (t.faces == 0) r.add_violation(obj, "object " + std::to_string(obj + 1) + " has no interface: it vanished at this resolution");
    else if (obj < static_cast<int>(expected_euler.size()) && t.euler != expected_euler[obj])
      r.add_violation(obj, "object " + std::to_string(obj + 1) + ": interface Euler characteristic " + std::to_string(t.euler) +
                               ", input " + std::to_string(expected_euler[obj]));
    topology.push_back(t);
  }
  return r;
}

}  // namespace hexref
