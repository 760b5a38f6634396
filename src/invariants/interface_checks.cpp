#include <algorithm>
#include <numeric>
#include <string>

#include "invariants/face_coverage.h"
#include "invariants/face_table.h"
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

// Sorted (key, quad * 4 + position) records stand in for maps from a key to the quads in insertion order.
struct EdgeUse {
  uint32_t a, b, use;
  bool operator<(const EdgeUse& o) const { return a != o.a ? a < o.a : b != o.b ? b < o.b : use < o.use; }
};

InterfaceTopology analyse(int object, const std::vector<Quad>& quads, InvariantReport& r) {
  InterfaceTopology t;
  t.object = object;
  t.faces = static_cast<int64_t>(quads.size());
  std::vector<EdgeUse> edges;                      // (min, max) edge ids
  std::vector<std::pair<uint32_t, uint32_t>> around;  // (vertex, quad * 4 + position)
  edges.reserve(quads.size() * 4);
  around.reserve(quads.size() * 4);
  for (size_t q = 0; q < quads.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      const uint32_t a = quads[q].v[i], b = quads[q].v[(i + 1) % 4];
      const uint32_t use = static_cast<uint32_t>(q * 4 + i);
      edges.push_back({std::min(a, b), std::max(a, b), use});
      around.push_back({a, use});
    }
  std::sort(edges.begin(), edges.end());
  std::sort(around.begin(), around.end());
  // Group boundaries: edge_start[g] .. edge_start[g + 1] is one edge.
  std::vector<uint32_t> edge_start;
  for (size_t i = 0; i < edges.size(); ++i)
    if (i == 0 || edges[i].a != edges[i - 1].a || edges[i].b != edges[i - 1].b) edge_start.push_back(static_cast<uint32_t>(i));
  edge_start.push_back(static_cast<uint32_t>(edges.size()));
  int64_t vertex_count = 0;
  for (size_t i = 0; i < around.size(); ++i) vertex_count += i == 0 || around[i].first != around[i - 1].first;
  t.vertices = vertex_count;
  t.edges = static_cast<int64_t>(edge_start.size() - 1);
  t.euler = t.vertices - t.edges + t.faces;
  std::vector<int> parent(quads.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t g = 0; g + 1 < edge_start.size(); ++g) {
    const uint32_t lo = edge_start[g], hi = edge_start[g + 1];
    if (hi - lo != 2) {
      t.manifold = false;
      r.add_violation(object, "object " + std::to_string(object + 1) + ": interface edge (" + std::to_string(edges[lo].a) +
                                  ", " + std::to_string(edges[lo].b) + ") has " + std::to_string(hi - lo) + " quads");
    }
    const int first = static_cast<int>(edges[lo].use / 4);
    for (uint32_t i = lo + 1; i < hi; ++i) parent[find(parent, static_cast<int>(edges[i].use / 4))] = find(parent, first);
  }
  // The quads using edge (a, b), a < b: a range of `edges`.
  auto edge_range = [&](uint32_t a, uint32_t b) {
    const auto lo = std::lower_bound(edges.begin(), edges.end(), EdgeUse{a, b, 0});
    auto hi = lo;
    while (hi != edges.end() && hi->a == a && hi->b == b) ++hi;
    return std::make_pair(lo, hi);
  };
  // Vertex manifoldness: the quads around a vertex must form one fan (connected through edges at the vertex).
  std::vector<int> fs, p;
  for (size_t i = 0; i < around.size();) {
    const uint32_t v = around[i].first;
    fs.clear();
    for (; i < around.size() && around[i].first == v; ++i) fs.push_back(static_cast<int>(around[i].second / 4));
    // The position of quad g among fs (its last occurrence, as a map assigned in order would keep).
    auto local = [&](int g) {
      for (size_t k = fs.size(); k-- > 0;)
        if (fs[k] == g) return static_cast<int>(k);
      return 0;
    };
    p.resize(fs.size());
    std::iota(p.begin(), p.end(), 0);
    for (int q : fs)
      for (int k = 0; k < 4; ++k) {
        const uint32_t a = quads[q].v[k], b = quads[q].v[(k + 1) % 4];
        if (a != v && b != v) continue;
        const uint32_t other = a == v ? b : a;
        const auto [lo, hi] = edge_range(std::min(v, other), std::max(v, other));
        for (auto it = lo; it != hi; ++it) p[find(p, local(static_cast<int>(it->use / 4)))] = find(p, local(q));
      }
    int roots = 0;
    for (size_t k = 0; k < p.size(); ++k) roots += find(p, static_cast<int>(k)) == static_cast<int>(k);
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
                                 const std::vector<int64_t>& expected_euler, std::vector<InterfaceTopology>& topology,
                                 bool open_boundary_is_exterior) {
  InvariantReport r{"I-IFACE", "each object's interface is a closed 2-manifold with the input's Euler characteristic", 0, 0, {}};
  const int objects = static_cast<int>(parent_region.size());
  std::vector<std::vector<Quad>> quads(objects);
  {
    // A face seen by two or more hexes joins its first and last hex; the quad keeps its first hex's order.
    // On a non-box domain the open boundary is interface too, so every face is needed there.
    const FaceTable faces(mesh, open_boundary_is_exterior ? FaceTable::Faces::All : FaceTable::Faces::RegionBoundaries);
    auto add_quad = [&](int a, int b, const FaceTable::Entry& face) {
      for (int obj = 0; obj < objects; ++obj) {
        const int inner = obj + 1, outer = parent_region[obj];
        if ((a == inner && b == outer) || (b == inner && a == outer)) quads[obj].push_back({FaceTable::cyclic(mesh, face)});
      }
    };
    faces.for_each_group([&](const FaceTable::Group& g) {
      if (g.size() < 2 && !open_boundary_is_exterior) return;
      const FaceTable::Entry& first = faces.entries()[g.begin];
      const int a = mesh.region[first.hex()], b = g.size() < 2 ? 0 : mesh.region[faces.entries()[g.end - 1].hex()];
      if (a == b) return;
      add_quad(a, b, first);
    });
    // A coarse face covered through hanging nodes (boundary merging) separates the coarse hex from each finer
    // hex under it: the finer faces are the interface there, so the quad mesh stays conforming.
    for (const FaceCover& c : covered_faces(mesh, faces)) {
      const int coarse = mesh.region[faces.entries()[c.coarse].hex()];
      for (int i = 0; i < c.count; ++i) {
        const FaceTable::Entry& fine = faces.entries()[c.fine[i]];
        if (mesh.region[fine.hex()] != coarse) add_quad(mesh.region[fine.hex()], coarse, fine);
      }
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
