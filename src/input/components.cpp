#include "input/components.h"

#include <numeric>

#include "core/error.h"

namespace hexref {
namespace {

struct DisjointSets {
  std::vector<uint32_t> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

void check_indices(const std::string& file, const SurfaceMesh& mesh) {
  const size_t n = mesh.vertices.size();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t v : mesh.triangles[t])
      if (v >= n)
        throw Error(ErrorKind::Garbage,
                    file + ": triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                        " but there are only " + std::to_string(n) + " vertices",
                    file, {static_cast<int64_t>(t)});
}

}  // namespace

std::vector<SurfaceObject> split_components(const std::string& file, const SurfaceMesh& mesh) {
  check_indices(file, mesh);
  DisjointSets sets(mesh.vertices.size());
  for (const Tri& t : mesh.triangles) {
    sets.unite(t[0], t[1]);
    sets.unite(t[1], t[2]);
  }
  constexpr int64_t kNone = -1;
  std::vector<int64_t> component_of_root(mesh.vertices.size(), kNone);
  std::vector<int64_t> local_index(mesh.vertices.size(), kNone);
  std::vector<SurfaceObject> objects;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Tri& tri = mesh.triangles[t];
    int64_t& c = component_of_root[sets.find(tri[0])];
    if (c == kNone) {
      c = static_cast<int64_t>(objects.size());
      objects.push_back({});
      objects.back().file = file;
      objects.back().component = static_cast<int>(c);
    }
    SurfaceObject& obj = objects[c];
    Tri local{};
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = tri[k];
      if (local_index[v] == kNone) {
        local_index[v] = static_cast<int64_t>(obj.mesh.vertices.size());
        obj.mesh.vertices.push_back(mesh.vertices[v]);
        obj.source_vertex.push_back(v);
      }
      local[k] = static_cast<uint32_t>(local_index[v]);
    }
    obj.mesh.triangles.push_back(local);
    obj.source_triangle.push_back(static_cast<int64_t>(t));
  }
  return objects;
}

}  // namespace hexref
