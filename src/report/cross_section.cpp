#include "report/cross_section.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

namespace hexref {

namespace {

using Rgb = std::array<uint8_t, 3>;

Rgb region_colour(int region) {
  static const Rgb palette[] = {{222, 226, 230}, {230, 120, 80}, {90, 160, 220}, {120, 190, 110},
                                {200, 160, 220}, {240, 200, 90}, {150, 120, 100}, {100, 200, 200}};
  return palette[region % 8];
}

struct P2 { double x, y; };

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

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), pixels_(size_t(w) * h, Rgb{255, 255, 255}) {}
  void fill(const std::vector<P2>& poly, Rgb c) {
    double ymin = 1e300, ymax = -1e300;
    for (auto p : poly) { ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y); }
    for (int y = std::max(0, int(std::ceil(ymin - 0.5))); y <= std::min(h_ - 1, int(std::floor(ymax - 0.5))); ++y) {
      const double sy = y + 0.5;
      std::vector<double> xs;
      for (size_t i = 0; i < poly.size(); ++i) {
        const P2 a = poly[i], b = poly[(i + 1) % poly.size()];
        if ((a.y <= sy) != (b.y <= sy)) xs.push_back(a.x + (sy - a.y) / (b.y - a.y) * (b.x - a.x));
      }
      std::sort(xs.begin(), xs.end());
      for (size_t i = 0; i + 1 < xs.size(); i += 2)
        for (int x = std::max(0, int(std::ceil(xs[i] - 0.5))); x <= std::min(w_ - 1, int(std::floor(xs[i + 1] - 0.5))); ++x)
          pixels_[size_t(y) * w_ + x] = c;
    }
  }
  void line(P2 a, P2 b, Rgb c) {
    const int n = int(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y))) + 1;
    for (int i = 0; i <= n; ++i) {
      const int x = int(a.x + (b.x - a.x) * i / n), y = int(a.y + (b.y - a.y) * i / n);
      if (x >= 0 && y >= 0 && x < w_ && y < h_) pixels_[size_t(y) * w_ + x] = c;
    }
  }
  void write(std::FILE* f) const {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw Error(ErrorKind::WriteFailed, "libpng failed to write the picture");
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, w_, h_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = h_ - 1; y >= 0; --y)  // image rows top to bottom = +y downwards
      png_write_row(png, reinterpret_cast<png_const_bytep>(&pixels_[size_t(y) * w_]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  }

 private:
  int w_, h_;
  std::vector<Rgb> pixels_;
};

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
  write_file_atomically(path, [&](std::FILE* f) { canvas.write(f); });
}

}  // namespace hexref
