#include "report/canvas.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "report/canvas_font.h"

namespace hexref {

Canvas::Canvas(int width, int height) : w_(width), h_(height), pixels_(size_t(width) * height, Rgb{255, 255, 255}) {}

void Canvas::fill(const std::vector<P2>& poly, Rgb c) {
  double ymin = 1e300, ymax = -1e300;
  for (auto p : poly) ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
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

void Canvas::line(P2 a, P2 b, Rgb c) {
  const int n = int(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y))) + 1;
  for (int i = 0; i <= n; ++i) {
    const int x = int(a.x + (b.x - a.x) * i / n), y = int(a.y + (b.y - a.y) * i / n);
    if (x >= 0 && y >= 0 && x < w_ && y < h_) pixels_[size_t(y) * w_ + x] = c;
  }
}

void Canvas::rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, std::min(y0, y1)); y <= std::min(h_ - 1, std::max(y0, y1)); ++y)
    for (int x = std::max(0, std::min(x0, x1)); x <= std::min(w_ - 1, std::max(x0, x1)); ++x)
      pixels_[size_t(y) * w_ + x] = c;
}

namespace {

const font::Glyph* glyph_of(char c) {
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const font::Glyph& g : font::kGlyphs)
    if (g.c == lower) return &g;
  return nullptr;
}

}  // namespace

int Canvas::text_width(const std::string& s, int scale) { return static_cast<int>(s.size()) * 6 * scale; }

int Canvas::text(int x, int y, const std::string& s, Rgb c, int scale) {
  int cx = x;
  for (char ch : s) {
    const font::Glyph* g = glyph_of(ch);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col) {
        const bool on = g ? g->rows[row][col] == '#' : (row == 0 || row == 6 || col == 0 || col == 4);
        if (on) rect(cx + col * scale, y + (6 - row) * scale, cx + (col + 1) * scale - 1, y + (7 - row) * scale - 1, c);
      }
    cx += 6 * scale;
  }
  return cx - x;
}

void Canvas::write_png(std::FILE* f) const {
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

}  // namespace hexref
