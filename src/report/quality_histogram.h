// The quality histogram of a hex mesh, for people: the scaled Jacobian of every hex binned on [lo, 1] and drawn as a
// PNG with a logarithmic count axis (the worst hexes are few; a linear axis hides them), the minimum and the mean
// marked and labelled. `hexref mesh --histogram` and `hexref check --histogram` write it. Deterministic.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hexref {

struct ScaledJacobianBins {
  double lo = 0;             // left edge of the first bin: 0, or the tenth at or below the minimum when negative
  double width = 0.02;       // bin width
  std::vector<int64_t> counts;  // bin i holds [lo + i width, lo + (i + 1) width); the last one includes 1
  double min = 1, mean = 0;
  int64_t total = 0;
};

// Values below -1 count as -1 (degenerate hexes report -1); NaN as -1 too.
ScaledJacobianBins bin_scaled_jacobians(const std::vector<double>& values, double width = 0.02);

// width x height pixels; throws Error(WriteFailed) and leaves nothing when the file cannot be written.
void write_quality_histogram_png(const std::string& path, const ScaledJacobianBins& bins, int width = 900,
                                 int height = 520);

}  // namespace hexref
