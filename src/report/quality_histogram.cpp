#include "report/quality_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "report/canvas.h"

namespace hexref {

ScaledJacobianBins bin_scaled_jacobians(const std::vector<double>& values, double width) {
  ScaledJacobianBins b;
  b.width = width;
  double sum = 0;
  for (double v : values) {
    const double q = std::isnan(v) ? -1 : std::clamp(v, -1.0, 1.0);
    b.min = std::min(b.min, q);
    sum += q;
  }
  b.total = static_cast<int64_t>(values.size());
  if (b.total) b.mean = sum / b.total;
  b.lo = b.min < 0 ? std::max(-1.0, std::floor(b.min * 10) / 10) : 0.0;
  const int n = std::max(1, static_cast<int>(std::lround((1 - b.lo) / width)));
  b.counts.assign(n, 0);
  for (double v : values) {
    const double q = std::isnan(v) ? -1 : std::clamp(v, -1.0, 1.0);
    ++b.counts[std::clamp(static_cast<int>((q - b.lo) / width), 0, n - 1)];
  }
  return b;
}

namespace {

Rgb bar_colour(double value) {
  if (value < 0) return {200, 50, 50};
  if (value < 0.2) return {235, 140, 60};
  if (value < 0.5) return {235, 200, 70};
  return {100, 175, 100};
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string count_label(int decade) {
  if (decade <= 4) return std::to_string(static_cast<int64_t>(std::llround(std::pow(10.0, decade))));
  return "1e" + std::to_string(decade);
}

}  // namespace

void write_quality_histogram_png(const std::string& path, const ScaledJacobianBins& bins, int width, int height) {
  Canvas canvas(width, height);
  const int left = 80, right = width - 30, bottom = 60, top = height - 50;
  const Rgb ink{40, 40, 40}, grid{225, 225, 225};
  const int64_t most = bins.counts.empty() ? 1 : std::max<int64_t>(1, *std::max_element(bins.counts.begin(), bins.counts.end()));
  const int decades = std::max(1, static_cast<int>(std::ceil(std::log10(static_cast<double>(most)) - 1e-12)));
  // A count c >= 1 stands log10(c) + 1 decades high, so a single hex is still a visible bar.
  const auto y_of = [&](double decade) { return bottom + static_cast<int>(std::lround((decade + 1) / (decades + 1) * (top - bottom))); };
  const auto x_of = [&](double q) { return left + static_cast<int>(std::lround((q - bins.lo) / (1 - bins.lo) * (right - left))); };
  for (int d = 0; d <= decades; ++d) {
    canvas.rect(left, y_of(d), right, y_of(d), grid);
    const std::string label = count_label(d);
    canvas.text(left - 8 - Canvas::text_width(label), y_of(d) - 7, label, ink);
  }
  for (size_t i = 0; i < bins.counts.size(); ++i) {
    if (bins.counts[i] == 0) continue;
    const double q0 = bins.lo + i * bins.width;
    canvas.rect(x_of(q0) + 1, bottom, x_of(q0 + bins.width) - 1, y_of(std::log10(static_cast<double>(bins.counts[i]))),
                bar_colour(q0 + bins.width / 2));
  }
  canvas.rect(left, bottom, right, bottom, ink);
  canvas.rect(left, bottom, left, top, ink);
  for (int t = static_cast<int>(std::lround(bins.lo * 10)); t <= 10; t += 2) {
    const int x = x_of(t / 10.0);
    canvas.rect(x, bottom - 6, x, bottom, ink);
    const std::string label = t == 0 ? "0" : t == 10 ? "1" : fixed(t / 10.0, 1);
    canvas.text(x - Canvas::text_width(label) / 2, bottom - 26, label, ink);
  }
  const auto marker = [&](double q, Rgb colour, const std::string& label, int row) {
    const int x = x_of(q);
    for (int y = bottom; y <= top; y += 6) canvas.rect(x, y, x, std::min(top, y + 3), colour);
    const int w = Canvas::text_width(label);
    canvas.text(std::clamp(x + 6, left, right - w), top - 18 - row * 20, label, colour);
  };
  if (bins.total) {
    marker(bins.min, {180, 30, 30}, "min " + fixed(bins.min, 3), 0);
    marker(bins.mean, {40, 80, 170}, "mean " + fixed(bins.mean, 3), 1);
  }
  const std::string title = "scaled jacobian of " + std::to_string(bins.total) + " hexes, count (log)";
  canvas.text(left, height - 30, title, ink);
  const std::string axis = "scaled jacobian";
  canvas.text((left + right - Canvas::text_width(axis)) / 2, 8, axis, ink);
  write_file_atomically(path, [&](std::FILE* f) { canvas.write_png(f); });
}

}  // namespace hexref
