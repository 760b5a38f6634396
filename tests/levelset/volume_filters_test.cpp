// Volume filters before contouring: block averaging (geometry moves to the block centres) and binomial smoothing
// (constants and, away from the border, linear ramps are kept; a step is spread).
#include <gtest/gtest.h>

#include "core/error.h"
#include "levelset/scalar_volume.h"

namespace hexref::testing {
namespace {

ScalarVolume ramp(std::array<int64_t, 3> dims) {
  ScalarVolume v;
  v.dims = dims;
  v.spacing = {1, 2, 3};
  v.origin = {10, 20, 30};
  for (int64_t k = 0; k < dims[2]; ++k)
    for (int64_t j = 0; j < dims[1]; ++j)
      for (int64_t i = 0; i < dims[0]; ++i) v.values.push_back(static_cast<double>(i + 10 * j + 100 * k));
  return v;
}

TEST(VolumeFilters, DownsampleAveragesBlocksAndMovesTheOrigin) {
  const ScalarVolume v = ramp({4, 4, 3});
  const ScalarVolume d = downsample(v, {2, 2, 1});
  EXPECT_EQ(d.dims, (std::array<int64_t, 3>{2, 2, 3}));
  EXPECT_EQ(d.spacing, (Vec3{2, 4, 3}));
  EXPECT_EQ(d.origin, (Vec3{10.5, 21, 30}));
  // Block (0,0,0) averages i in {0,1}, j in {0,1}: 0.5 + 5.
  EXPECT_DOUBLE_EQ(d.at(0, 0, 0), 5.5);
  EXPECT_DOUBLE_EQ(d.at(1, 1, 2), 2.5 + 25 + 200);
  EXPECT_THROW(downsample(v, {0, 1, 1}), Error);
}

TEST(VolumeFilters, BinomialSmoothingKeepsRampsAndSpreadsSteps) {
  const ScalarVolume v = ramp({7, 6, 5});
  const ScalarVolume s = binomial_smooth(v, 2);
  for (int64_t k = 2; k < 3; ++k)
    for (int64_t j = 2; j < 4; ++j)
      for (int64_t i = 2; i < 5; ++i) EXPECT_DOUBLE_EQ(s.at(i, j, k), v.at(i, j, k));
  ScalarVolume step = v;
  for (int64_t k = 0; k < 5; ++k)
    for (int64_t j = 0; j < 6; ++j)
      for (int64_t i = 0; i < 7; ++i) step.values[i + 7 * (j + 6 * k)] = i < 3 ? 0 : 1000;
  const ScalarVolume t = binomial_smooth(step, 1);
  EXPECT_DOUBLE_EQ(t.at(2, 3, 2), 250);
  EXPECT_DOUBLE_EQ(t.at(3, 3, 2), 750);
  EXPECT_DOUBLE_EQ(t.at(0, 0, 0), 0);
  EXPECT_DOUBLE_EQ(t.at(6, 5, 4), 1000);
  EXPECT_EQ(binomial_smooth(v, 0).values, v.values);
  EXPECT_THROW(binomial_smooth(v, -1), Error);
}

}  // namespace
}  // namespace hexref::testing
