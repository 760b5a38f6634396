// The quality histogram (report/quality_histogram.h): its bins, and the picture read back with libpng.
#include "report/quality_histogram.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace hexref {
namespace {

struct Picture {
  int width = 0, height = 0;
  std::vector<std::array<uint8_t, 3>> pixels;  // row 0 = top
  std::array<uint8_t, 3> at(int x, int y_from_bottom) const { return pixels[size_t(height - 1 - y_from_bottom) * width + x]; }
};

Picture read_png(const std::string& path) {
  Picture p;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return p;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    return Picture{};
  }
  png_init_io(png, f);
  png_read_info(png, info);
  p.width = static_cast<int>(png_get_image_width(png, info));
  p.height = static_cast<int>(png_get_image_height(png, info));
  EXPECT_EQ(png_get_color_type(png, info), PNG_COLOR_TYPE_RGB);
  p.pixels.resize(size_t(p.width) * p.height);
  for (int y = 0; y < p.height; ++y) png_read_row(png, reinterpret_cast<png_bytep>(&p.pixels[size_t(y) * p.width]), nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return p;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(QualityHistogram, BinsCountEveryHexOnce) {
  const ScaledJacobianBins b = bin_scaled_jacobians({1.0, 0.99, 0.5, 0.51, 0.031, -0.15, NAN, -3});
  EXPECT_EQ(b.total, 8);
  EXPECT_DOUBLE_EQ(b.lo, -1.0);  // NaN and -3 count as -1
  EXPECT_DOUBLE_EQ(b.min, -1.0);
  int64_t sum = 0;
  for (int64_t c : b.counts) sum += c;
  EXPECT_EQ(sum, 8);
  ASSERT_EQ(b.counts.size(), 100u);
  EXPECT_EQ(b.counts.back(), 2);  // 1 and 0.99 share [0.98, 1]
  EXPECT_EQ(b.counts[0], 2);      // the two -1s
  EXPECT_EQ(b.counts[(0.5 + 1) / 0.02], 2);  // 0.5 and 0.51 in [0.50, 0.52)
  const ScaledJacobianBins positive = bin_scaled_jacobians({0.25, 0.75});
  EXPECT_DOUBLE_EQ(positive.lo, 0);
  EXPECT_EQ(positive.counts.size(), 50u);
  EXPECT_DOUBLE_EQ(positive.mean, 0.5);
  const ScaledJacobianBins negative = bin_scaled_jacobians({-0.15, 0.9});
  EXPECT_DOUBLE_EQ(negative.lo, -0.2);
}

TEST(QualityHistogram, PictureShowsTheBarsInTheirColoursAndIsDeterministic) {
  const auto dir = std::filesystem::temp_directory_path() / "hexref_histogram_test";
  std::filesystem::create_directories(dir);
  std::vector<double> values(1000, 0.95);
  values.push_back(-0.05);  // one inverted hex: a red bar one decade below... still visible
  const ScaledJacobianBins b = bin_scaled_jacobians(values);
  const std::string a = (dir / "a.png").string(), c = (dir / "c.png").string();
  write_quality_histogram_png(a, b, 900, 520);
  write_quality_histogram_png(c, b, 900, 520);
  EXPECT_EQ(slurp(a), slurp(c));
  const Picture p = read_png(a);
  ASSERT_EQ(p.width, 900);
  ASSERT_EQ(p.height, 520);
  // Plot area x in [80, 870] for q in [-0.1, 1]; bars stand on y = 60.
  const auto x_of = [](double q) { return 80 + static_cast<int>((q + 0.1) / 1.1 * 790); };
  const auto green = p.at(x_of(0.95), 70), red = p.at(x_of(-0.05) + 2, 62);
  EXPECT_GT(int(green[1]), int(green[0]));  // green bar at 0.95
  EXPECT_GT(int(red[0]), 150);              // the inverted hex's red bar
  EXPECT_LT(int(red[1]), 100);
  const auto empty = p.at(x_of(0.5), 200);  // no hex near 0.5: background (or a grid line)
  EXPECT_GE(int(empty[0]), 200);
  std::filesystem::remove_all(dir);
}

TEST(QualityHistogram, AnUnwritablePathIsWriteFailedAndLeavesNothing) {
  const std::string path = "/nonexistent-folder-hexref/q.png";
  try {
    write_quality_histogram_png(path, bin_scaled_jacobians({0.5}));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::WriteFailed);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace hexref
