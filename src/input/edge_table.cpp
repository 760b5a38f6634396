#include "input/edge_table.h"

#include <algorithm>
#include <tuple>

namespace hexref {

EdgeTable build_edge_table(const SurfaceMesh& mesh) {
  EdgeTable table;
  table.uses.reserve(mesh.triangles.size() * 3);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Tri& tri = mesh.triangles[t];
    for (uint8_t k = 0; k < 3; ++k) {
      const uint32_t u = tri[k], v = tri[(k + 1) % 3];
      if (u == v) continue;
      table.uses.push_back({std::min(u, v), std::max(u, v), static_cast<uint32_t>(t), k, u < v});
    }
  }
  std::sort(table.uses.begin(), table.uses.end(), [](const EdgeUse& p, const EdgeUse& q) {
    return std::tie(p.lo, p.hi, p.triangle, p.slot) < std::tie(q.lo, q.hi, q.triangle, q.slot);
  });
  for (size_t i = 0; i < table.uses.size(); ++i)
    if (i == 0 || table.uses[i].lo != table.uses[i - 1].lo || table.uses[i].hi != table.uses[i - 1].hi)
      table.begin.push_back(i);
  table.begin.push_back(table.uses.size());
  return table;
}

}  // namespace hexref
