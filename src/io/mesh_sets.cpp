#include "io/mesh_sets.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <utility>

#include "invariants/face_coverage.h"
#include "invariants/face_table.h"

namespace hexref {

namespace {

HexSide side_of(const FaceTable::Entry& e) { return {static_cast<uint32_t>(e.hex()), static_cast<uint8_t>(e.face())}; }

int32_t region_of(const HexMesh& mesh, uint64_t hex) { return mesh.region.empty() ? 0 : mesh.region[hex]; }

// Which of the 6 box planes (xmin, xmax, ymin, ...) all 4 corners of the face lie on; -1 for none.
int box_plane(const HexMesh& mesh, const std::array<uint32_t, 4>& face, const Vec3& lo, const Vec3& hi) {
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high) {
      const double plane = high ? hi[axis] : lo[axis];
      bool on = true;
      for (uint32_t v : face) on = on && mesh.vertices[v][axis] == plane;
      if (on) return 2 * axis + high;
    }
  return -1;
}

std::vector<uint32_t> nodes_of(const HexMesh& mesh, const std::vector<HexSide>& sides) {
  std::vector<uint32_t> nodes;
  nodes.reserve(4 * sides.size());
  for (const HexSide& s : sides)
    for (int k : kHexFaces[s.face]) nodes.push_back(mesh.hexes[s.hex][k]);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void add(MeshSets& sets, std::string side_name, std::vector<HexSide> sides) {
  if (sides.empty()) return;
  std::sort(sides.begin(), sides.end());
  sets.side_sets.push_back({std::move(side_name), std::move(sides)});
}

std::array<std::vector<HexSide>, 6> box_sides(const HexMesh& mesh, const FaceTable& table) {
  std::array<std::vector<HexSide>, 6> box;
  if (mesh.vertices.empty()) return box;
  Vec3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Vec3& p : mesh.vertices)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  for (uint32_t e : open_faces(mesh, table)) {
    const FaceTable::Entry& entry = table.entries()[e];
    const int plane = box_plane(mesh, FaceTable::cyclic(mesh, entry), lo, hi);
    if (plane >= 0) box[plane].push_back(side_of(entry));
  }
  return box;
}

// (region of the hexes, region they face) -> the sides.
std::map<std::pair<int32_t, int32_t>, std::vector<HexSide>> interface_sides(const HexMesh& mesh, const FaceTable& table) {
  std::map<std::pair<int32_t, int32_t>, std::vector<HexSide>> sides;
  auto pair_up = [&](const FaceTable::Entry& a, const FaceTable::Entry& b) {
    const int32_t ra = region_of(mesh, a.hex()), rb = region_of(mesh, b.hex());
    if (ra != rb) sides[{ra, rb}].push_back(side_of(a));
  };
  table.for_each_group([&](const FaceTable::Group& g) {
    if (g.size() != 2) return;
    const FaceTable::Entry& a = table.entries()[g.begin];
    const FaceTable::Entry& b = table.entries()[g.begin + 1];
    pair_up(a, b);
    pair_up(b, a);
  });
  for (const FaceCover& c : covered_faces(mesh, table)) {
    const FaceTable::Entry& coarse = table.entries()[c.coarse];
    bool coarse_added = false;
    for (int i = 0; i < c.count; ++i) {
      const FaceTable::Entry& fine = table.entries()[c.fine[i]];
      const int32_t rc = region_of(mesh, coarse.hex()), rf = region_of(mesh, fine.hex());
      if (rc == rf) continue;
      pair_up(fine, coarse);
      if (!coarse_added) pair_up(coarse, fine), coarse_added = true;  // one coarse side, however many finer ones
    }
  }
  return sides;
}

}  // namespace

std::string region_set_name(const HexMesh& mesh, int32_t region) {
  if (mesh.region.empty()) return "hexes";
  return region == 0 ? "exterior" : "object_" + std::to_string(region);
}

MeshSets mesh_sets(const HexMesh& mesh) {
  MeshSets sets;
  sets.regions = mesh.region;
  std::sort(sets.regions.begin(), sets.regions.end());
  sets.regions.erase(std::unique(sets.regions.begin(), sets.regions.end()), sets.regions.end());
  if (mesh.region.empty()) sets.regions = {0};

  const FaceTable table(mesh);
  static constexpr const char* kBoxNames[6] = {"box_xmin", "box_xmax", "box_ymin", "box_ymax", "box_zmin", "box_zmax"};
  std::array<std::vector<HexSide>, 6> box = box_sides(mesh, table);
  for (int p = 0; p < 6; ++p) {
    if (box[p].empty()) continue;
    sets.node_sets.push_back({kBoxNames[p], nodes_of(mesh, box[p])});
    add(sets, kBoxNames[p], std::move(box[p]));
  }
  auto sides = interface_sides(mesh, table);
  for (auto& [pair, list] : sides) {
    const auto [a, b] = pair;
    if (a > b) continue;  // each interface once, with both of its sides
    std::vector<HexSide>& back = sides[{b, a}];
    std::vector<uint32_t> nodes = nodes_of(mesh, list), more = nodes_of(mesh, back), both;
    std::set_union(nodes.begin(), nodes.end(), more.begin(), more.end(), std::back_inserter(both));
    const std::string na = region_set_name(mesh, a), nb = region_set_name(mesh, b);
    sets.node_sets.push_back({na + "_and_" + nb, std::move(both)});
    add(sets, na + "_to_" + nb, std::move(list));
    add(sets, nb + "_to_" + na, std::move(back));
  }
  return sets;
}

}  // namespace hexref
