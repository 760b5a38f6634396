#include "subdivide/hanging_nodes.h"

#include <algorithm>
#include <array>

namespace hexref {

std::vector<HangingNode> find_hanging_nodes(const std::vector<LatticeBox>& boxes, VertexHash& vertices) {
  std::vector<HangingNode> found;  // then sorted by vertex, keeping the first found per vertex
  for (const LatticeBox& box : boxes) {
    const uint32_t block = box.block;
    const LatticeIndex o = box.origin;
    const uint32_t h = box.size;
    if (h < 2) continue;
    const uint32_t m = h / 2;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        // Face corners in a fixed order, then its 4 edge midpoints and centre.
        auto at = [&](uint32_t u, uint32_t v) {
          uint32_t c[3];
          c[axis] = side * h;
          c[(axis + 1) % 3] = u;
          c[(axis + 2) % 3] = v;
          return LatticeIndex{o.i + c[0], o.j + c[1], o.k + c[2]};
        };
        const std::array<LatticeIndex, 4> fc = {at(0, 0), at(h, 0), at(h, h), at(0, h)};
        uint32_t id;
        if (vertices.find_lattice_point(block, at(m, m), id))
          found.push_back(HangingNode{id, 4, {vertices.lattice_point(block, fc[0]), vertices.lattice_point(block, fc[1]),
                                              vertices.lattice_point(block, fc[2]), vertices.lattice_point(block, fc[3])}});
        for (int e = 0; e < 4; ++e) {
          const LatticeIndex a = fc[e], b = fc[(e + 1) % 4];
          if (vertices.find_lattice_point(block, {(a.i + b.i) / 2, (a.j + b.j) / 2, (a.k + b.k) / 2}, id))
            found.push_back(HangingNode{id, 2, {vertices.lattice_point(block, a), vertices.lattice_point(block, b), 0, 0}});
        }
      }
  }
  std::stable_sort(found.begin(), found.end(), [](const HangingNode& a, const HangingNode& b) { return a.vertex < b.vertex; });
  std::vector<HangingNode> out;
  for (size_t i = 0; i < found.size(); ++i)
    if (i == 0 || found[i].vertex != found[i - 1].vertex) out.push_back(found[i]);
  return out;
}

}  // namespace hexref
