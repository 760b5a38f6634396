#include "pillow/pillowing.h"

#include <algorithm>
#include <array>

#include "features/interface_quads.h"
#include "quality/move_gate.h"

namespace hexref {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

// The copies of the interface vertices: copy[side][v] (side 0 inside the object, 1 outside), kNone elsewhere.
struct Copies {
  std::array<std::vector<uint32_t>, 2> copy;
  std::vector<uint32_t> origin;  // per copy (index copy id - first): its interface vertex
  std::vector<uint8_t> side;
  uint32_t first = 0;
};

bool refuse(PillowStats& stats, const std::string& why) {
  stats.applied = false;
  stats.not_applied_because = why;
  return false;
}

// `before`: the hexes as the final split made them (the caller keeps the whole mesh to restore it).
bool pillow(HexMesh& mesh, const std::vector<Hex>& before, const std::vector<int>& parent_region,
            const PillowOptions& options, PillowStats& stats) {
  if (!mesh.hanging.empty()) return refuse(stats, "the mesh has hanging nodes");
  if (!options.inside && !options.outside) return refuse(stats, "no side asked for");
  const InterfaceSet iface = interface_quads(mesh, parent_region);
  if (iface.quads.empty()) return refuse(stats, "no interface");
  for (const InterfaceQuad& q : iface.quads)
    if (q.object < 0) return refuse(stats, "a quad between two regions that are not object and parent");
  const size_t n = mesh.vertices.size();
  Copies c;
  c.first = static_cast<uint32_t>(n);
  for (int s = 0; s < 2; ++s) c.copy[s].assign(n, kNone);
  for (uint32_t v = 0; v < n; ++v) {
    if (iface.vertex_object[v] < 0) continue;
    ++stats.interface_vertices;
    for (int s = 0; s < 2; ++s) {
      if (!(s == 0 ? options.inside : options.outside)) continue;
      c.copy[s][v] = static_cast<uint32_t>(n + c.origin.size());
      c.origin.push_back(v);
      c.side.push_back(static_cast<uint8_t>(s));
    }
  }
  // Each hex at an interface vertex lies on one side of that vertex's interface: it takes the copy.
  std::vector<uint32_t> touched;  // hexes that take a copy
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    bool takes = false;
    for (uint32_t& v : mesh.hexes[e]) {
      const int object = v < n ? iface.vertex_object[v] : -1;
      if (object < 0) continue;
      const int r = mesh.region[e];
      const int side = r == object + 1 ? 0 : r == parent_region[object] ? 1 : -1;
      if (side < 0) return refuse(stats, "a hex of a third region touches an interface vertex");
      if (c.copy[side][v] == kNone) continue;  // this side gets no layer
      v = c.copy[side][v];
      takes = true;
    }
    if (takes) touched.push_back(static_cast<uint32_t>(e));
  }
  // The copies' targets: the mean centre of their side's hexes around the vertex (before the rewiring).
  std::vector<Vec3> target(c.origin.size(), Vec3{});
  std::vector<int> count(c.origin.size(), 0);
  for (uint32_t e : touched) {
    Vec3 centre{};
    for (uint32_t v : before[e]) centre = centre + mesh.vertices[v];
    centre = (1.0 / 8) * centre;
    for (uint32_t v : mesh.hexes[e])
      if (v >= c.first) target[v - c.first] = target[v - c.first] + centre, ++count[v - c.first];
  }
  // The vertex normals (out of the object): the sum of its interface quads' diagonal cross products.
  std::vector<Vec3> normal(n, Vec3{});
  for (const InterfaceQuad& q : iface.quads) {
    const Vec3 a = mesh.vertices[q.v[0]], b = mesh.vertices[q.v[1]], cc = mesh.vertices[q.v[2]], d = mesh.vertices[q.v[3]];
    const Vec3 qn = cross(cc - a, d - b);
    for (uint32_t v : q.v) normal[v] = normal[v] + qn;
  }
  // A copy moves off its interface along the normal (inside against it), by the distance to its side's hex
  // centres: the direction keeps every layer hex on its side of its quad; the distance scales with the cells.
  for (size_t i = 0; i < target.size(); ++i) {
    if (!count[i]) return refuse(stats, "an interface vertex without a hex on one side");
    const Vec3 p = mesh.vertices[c.origin[i]], centre = (1.0 / count[i]) * target[i];
    const Vec3 nv = normal[c.origin[i]];
    const double ln = norm(nv);
    if (!(ln > 0)) return refuse(stats, "an interface vertex whose quads' normals cancel");
    target[i] = p + ((c.side[i] == 0 ? -1.0 : 1.0) * norm(centre - p) / ln) * nv;
  }
  // The layer: inside, the quad reversed (its normal points out of the object) below its inside copies;
  // outside, the quad below its outside copies. Its level (a report field): the finest hex at its vertices.
  std::vector<int32_t> level_at;
  if (!mesh.level.empty()) {
    level_at.assign(n, 0);
    for (size_t e = 0; e < before.size(); ++e)
      for (uint32_t v : before[e]) level_at[v] = std::max(level_at[v], mesh.level[e]);
  }
  const size_t layer_start = mesh.hexes.size();
  for (const InterfaceQuad& q : iface.quads) {
    const std::array<uint32_t, 4> in = {q.v[0], q.v[3], q.v[2], q.v[1]};
    Hex inside, outside;
    for (int k = 0; k < 4; ++k) {
      inside[k] = in[k], inside[k + 4] = c.copy[0][in[k]];
      outside[k] = q.v[k], outside[k + 4] = c.copy[1][q.v[k]];
    }
    const int32_t l =
        level_at.empty() ? 0 : std::max({level_at[q.v[0]], level_at[q.v[1]], level_at[q.v[2]], level_at[q.v[3]]});
    auto add = [&](const Hex& h, int region) {
      mesh.hexes.push_back(h);
      mesh.region.push_back(region);
      if (!level_at.empty()) mesh.level.push_back(l);
    };
    if (options.inside) add(inside, q.object + 1);
    if (options.outside) add(outside, parent_region[q.object]);
  }
  stats.layer_hexes = static_cast<int64_t>(mesh.hexes.size() - layer_start);
  // Hexes per copy (the touched ones and the layer) for the validity rounds.
  std::vector<std::vector<uint32_t>> hexes_of(c.origin.size());
  for (uint32_t e : touched)
    for (uint32_t v : mesh.hexes[e])
      if (v >= c.first) hexes_of[v - c.first].push_back(e);
  for (size_t e = layer_start; e < mesh.hexes.size(); ++e)
    for (int k = 4; k < 8; ++k) hexes_of[mesh.hexes[e][k] - c.first].push_back(static_cast<uint32_t>(e));
  std::vector<double> alpha(c.origin.size(), options.alpha);
  mesh.vertices.resize(n + c.origin.size());
  auto place = [&](size_t i) {
    const Vec3 p = mesh.vertices[c.origin[i]];
    mesh.vertices[c.first + i] = p + alpha[i] * (target[i] - p);
  };
  for (size_t i = 0; i < c.origin.size(); ++i) place(i);
  std::vector<uint32_t> check(touched);
  for (size_t e = layer_start; e < mesh.hexes.size(); ++e) check.push_back(static_cast<uint32_t>(e));
  std::vector<uint8_t> halved(c.origin.size(), 0);
  for (int round = 0;; ++round) {
    std::vector<uint32_t> invalid;
    for (uint32_t e : check)
      if (!hex_valid(mesh.vertices, mesh.hexes[e])) invalid.push_back(e);
    if (invalid.empty()) break;
    if (round == options.halvings)
      return refuse(stats, std::to_string(invalid.size()) + " hexes not certified valid after " +
                               std::to_string(options.halvings) + " halvings (first: hex " + std::to_string(invalid[0]) + ")");
    std::vector<uint8_t> lower(c.origin.size(), 0);
    for (uint32_t e : invalid)
      for (uint32_t v : mesh.hexes[e])
        if (v >= c.first) lower[v - c.first] = 1;
    check.clear();
    for (size_t i = 0; i < lower.size(); ++i) {
      if (!lower[i]) continue;
      alpha[i] *= 0.5;
      halved[i] = 1;
      place(i);
      check.insert(check.end(), hexes_of[i].begin(), hexes_of[i].end());
    }
    std::sort(check.begin(), check.end());
    check.erase(std::unique(check.begin(), check.end()), check.end());
  }
  stats.copies = static_cast<int64_t>(c.origin.size());
  for (uint8_t h : halved) stats.halvings += h;
  stats.smallest_alpha = alpha.empty() ? 0 : *std::min_element(alpha.begin(), alpha.end());
  stats.applied = true;
  return true;
}

}  // namespace

void pillow_interfaces(HexMesh& mesh, const std::vector<int>& parent_region, const PillowOptions& options,
                       PillowStats& stats) {
  stats = {};
  if (!options.enabled) return;
  HexMesh original = mesh;
  if (!pillow(mesh, original.hexes, parent_region, options, stats)) mesh = std::move(original);
}

}  // namespace hexref
