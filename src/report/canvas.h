// An RGB raster for the report's pictures (cross-sections, the quality histogram): polygons, lines, rectangles
// and a 5x7 bitmap font for labels, written as PNG (libpng). y grows upwards (row 0 is the picture's bottom).
// Floating point only in the rasterisation; deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace hexref {

using Rgb = std::array<uint8_t, 3>;
struct P2 {
  double x, y;
};

class Canvas {
 public:
  Canvas(int width, int height);
  int width() const { return w_; }
  int height() const { return h_; }
  void fill(const std::vector<P2>& polygon, Rgb colour);  // scanline, pixel centres
  void line(P2 a, P2 b, Rgb colour);
  void rect(int x0, int y0, int x1, int y1, Rgb colour);  // filled, inclusive, clipped
  // Text with its lower-left corner at (x, y), each font pixel `scale` pixels wide; characters outside the font
  // ("0-9 a-z A-Z . , - + : % ( ) / = <" and space) are drawn as a box. Returns the width drawn.
  int text(int x, int y, const std::string& s, Rgb colour, int scale = 2);
  static int text_width(const std::string& s, int scale = 2);
  void write_png(std::FILE* f) const;  // throws Error(WriteFailed) when libpng fails

 private:
  int w_, h_;
  std::vector<Rgb> pixels_;
};

}  // namespace hexref
