#include "features/interface_quads.h"

#include <algorithm>
#include <climits>

#include "invariants/face_coverage.h"
#include "invariants/face_table.h"

namespace hexref {

InterfaceSet interface_quads(const HexMesh& mesh, const std::vector<int>& parent_region) {
  struct Face {
    std::array<uint32_t, 4> key;
    uint32_t hex;
    uint8_t face;
  };
  // Only faces whose 4 vertices all touch hexes of two regions can separate two regions. The filter depends on
  // the face's vertices alone, so a shared face is kept from both hexes or from neither: the pairs found below
  // are those of the full face list, in the same order, at a fraction of its memory (6 faces per hex) and sort.
  constexpr int32_t kUnseen = INT32_MIN, kMixed = INT32_MIN + 1;
  std::vector<int32_t> vertex_region(mesh.vertices.size(), kUnseen);
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (uint32_t v : mesh.hexes[e]) {
      int32_t& r = vertex_region[v];
      if (r == kUnseen) r = mesh.region[e];
      else if (r != mesh.region[e]) r = kMixed;
    }
  std::vector<Face> faces;
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (int f = 0; f < 6; ++f) {
      Face x{{}, static_cast<uint32_t>(e), static_cast<uint8_t>(f)};
      bool mixed = true;
      for (int i = 0; i < 4; ++i) {
        x.key[i] = mesh.hexes[e][kHexFaces[f][i]];
        mixed &= vertex_region[x.key[i]] == kMixed;
      }
      if (!mixed) continue;
      std::sort(x.key.begin(), x.key.end());
      faces.push_back(x);
    }
  std::vector<int32_t>().swap(vertex_region);
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.key != b.key ? a.key < b.key : a.hex < b.hex;
  });
  InterfaceSet s;
  s.vertex_object.assign(mesh.vertices.size(), -1);
  auto object_of = [&](int child, int parent) {
    return child >= 1 && child - 1 < static_cast<int>(parent_region.size()) && parent_region[child - 1] == parent
               ? child - 1
               : -1;
  };
  for (size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].key != faces[i + 1].key) continue;
    const Face& a = faces[i];
    const Face& b = faces[++i];
    const int ra = mesh.region[a.hex], rb = mesh.region[b.hex];
    if (ra == rb) continue;
    InterfaceQuad q;
    const Face* inner = &a;
    q.object = object_of(ra, rb);
    if (q.object < 0 && (q.object = object_of(rb, ra)) >= 0) inner = &b;
    for (int k = 0; k < 4; ++k) q.v[k] = mesh.hexes[inner->hex][kHexFaces[inner->face][k]];
    for (uint32_t v : q.v) s.vertex_object[v] = q.object;
    s.quads.push_back(q);
  }
  if (!mesh.hanging.empty()) {
    // Under a coarse face covered through hanging nodes (boundary merging, S59) the finer faces are the interface,
    // oriented out of the object's hex: as faces of the finer hex, or reversed when the coarse hex is the object's.
    const FaceTable table(mesh, FaceTable::Faces::RegionBoundaries);
    for (const FaceCover& c : covered_faces(mesh, table))
      for (int i = 0; i < c.count; ++i) {
        const FaceTable::Entry& fine = table.entries()[c.fine[i]];
        const int rf = mesh.region[fine.hex()], rc = mesh.region[table.entries()[c.coarse].hex()];
        if (rf == rc) continue;
        InterfaceQuad q;
        q.v = FaceTable::cyclic(mesh, fine);
        q.object = object_of(rf, rc);
        if (q.object < 0 && (q.object = object_of(rc, rf)) >= 0) std::reverse(q.v.begin(), q.v.end());
        for (uint32_t v : q.v) s.vertex_object[v] = q.object;
        s.quads.push_back(q);
      }
  }
  s.vertex_quad_start.assign(mesh.vertices.size() + 1, 0);
  for (const auto& q : s.quads)
    for (uint32_t v : q.v) ++s.vertex_quad_start[v + 1];
  for (size_t v = 0; v < mesh.vertices.size(); ++v) s.vertex_quad_start[v + 1] += s.vertex_quad_start[v];
  s.vertex_quads.resize(s.vertex_quad_start.back());
  std::vector<uint32_t> fill(s.vertex_quad_start.begin(), s.vertex_quad_start.end() - 1);
  for (uint32_t q = 0; q < s.quads.size(); ++q)
    for (uint32_t v : s.quads[q].v) s.vertex_quads[fill[v]++] = q;
  return s;
}

}  // namespace hexref
