#include "report/cross_section.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"
#include "report/canvas.h"

namespace hexref {

namespace {

Rgb region_colour(int region) {
  static const Rgb palette[] = {{222, 226, 230}, {230, 120, 80}, {90, 160, 220}, {120, 190, 110},
                                {200, 160, 220}, {240, 200, 90}, {150, 120, 100}, {100, 200, 200}};
  return palette[region % 8];
}

std::vector<P2> convex_hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end(), [](P2 a, P2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  size_t k = 0;
  auto turn = [](P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

void write_cross_section_png(const std::string& path, const HexMesh& mesh, const Box3& domain, double z, int width) {
  const Vec3 size = domain.size();
  const int height = std::max(1, int(std::lround(width * size.y / size.x)));
  Canvas canvas(width, height);
  auto to_pixel = [&](double x, double y) { return P2{(x - domain.lo.x) / size.x * width, (y - domain.lo.y) / size.y * height}; };
  std::vector<std::vector<P2>> outlines;
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    std::vector<P2> pts;
    for (const auto& edge : kHexEdges) {
      const Vec3 a = mesh.vertices[mesh.hexes[e][edge[0]]], b = mesh.vertices[mesh.hexes[e][edge[1]]];
      if ((a.z < z) == (b.z < z)) continue;
      const double t = (z - a.z) / (b.z - a.z);
      pts.push_back(to_pixel(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
    }
    if (pts.size() < 3) continue;
    std::vector<P2> hull = convex_hull(pts);
    canvas.fill(hull, region_colour(mesh.region.empty() ? 0 : mesh.region[e]));
    outlines.push_back(std::move(hull));
  }
  for (const auto& h : outlines)
    for (size_t i = 0; i < h.size(); ++i) canvas.line(h[i], h[(i + 1) % h.size()], {60, 60, 60});
  write_file_atomically(path, [&](std::FILE* f) { canvas.write_png(f); });
}

}  // namespace hexref
