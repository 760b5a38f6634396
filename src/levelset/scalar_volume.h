// A scalar volume: samples on a regular grid (paper S4: "a level set of known topology" given as samples).
// Voxel (i, j, k) is sample i + nx * (j + ny * k), at origin + (i * sx, j * sy, k * sz).
// Arithmetic: doubles. Every 8/16/32-bit integer and every float sample is held exactly (a double holds them all).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace hexref {

struct ScalarVolume {
  std::array<int64_t, 3> dims{0, 0, 0};
  Vec3 origin{0, 0, 0};
  Vec3 spacing{1, 1, 1};
  std::vector<double> values;
  std::string source;  // file name or analytic description, for messages and reports
  std::string format;  // "mhd", "nrrd-raw", "nrrd-gzip", "vtk-ascii", "vtk-binary", "vti-ascii", ... or "analytic"

  int64_t count() const { return dims[0] * dims[1] * dims[2]; }
  double at(int64_t i, int64_t j, int64_t k) const { return values[i + dims[0] * (j + dims[1] * k)]; }
  Vec3 point(int64_t i, int64_t j, int64_t k) const {
    return {origin.x + static_cast<double>(i) * spacing.x, origin.y + static_cast<double>(j) * spacing.y,
            origin.z + static_cast<double>(k) * spacing.z};
  }
};

// Block averaging by integer factors per axis (a factor of 1 keeps the axis); the last partial block averages
// what it has. The averaged sample sits at the centre of its block (origin moved accordingly).
ScalarVolume downsample(const ScalarVolume& v, const std::array<int, 3>& factor);
// `passes` passes of the separable binomial filter [1 2 1] / 4 along each axis (border samples repeated): about a
// Gaussian of sigma^2 = passes / 2 samples. Real scans need it where two isovalues' surfaces come closer than the
// mesher's finest cells (spec/levelset.md).
ScalarVolume binomial_smooth(const ScalarVolume& v, int passes);

}  // namespace hexref
