// Volume filters applied before contouring: block averaging and binomial smoothing (scalar_volume.h).
#include <algorithm>

#include "core/error.h"
#include "levelset/scalar_volume.h"

namespace hexref {

ScalarVolume downsample(const ScalarVolume& v, const std::array<int, 3>& factor) {
  ScalarVolume out;
  for (int a = 0; a < 3; ++a) {
    if (factor[a] < 1) throw Error(ErrorKind::BadOption, "--downsample factors must be at least 1");
    out.dims[a] = (v.dims[a] + factor[a] - 1) / factor[a];
    out.spacing[a] = v.spacing[a] * factor[a];
    out.origin[a] = v.origin[a] + 0.5 * (std::min<int64_t>(factor[a], v.dims[a]) - 1) * v.spacing[a];
  }
  out.values.assign(static_cast<size_t>(out.count()), 0.0);
  std::vector<int> n(static_cast<size_t>(out.count()), 0);
  for (int64_t k = 0; k < v.dims[2]; ++k)
    for (int64_t j = 0; j < v.dims[1]; ++j)
      for (int64_t i = 0; i < v.dims[0]; ++i) {
        const int64_t o = i / factor[0] + out.dims[0] * (j / factor[1] + out.dims[1] * (k / factor[2]));
        out.values[o] += v.at(i, j, k);
        ++n[o];
      }
  for (size_t o = 0; o < out.values.size(); ++o) out.values[o] /= n[o];
  out.source = v.source;
  out.format = v.format;
  return out;
}

ScalarVolume binomial_smooth(const ScalarVolume& v, int passes) {
  if (passes < 0 || passes > 16) throw Error(ErrorKind::BadOption, "--smooth-volume must be in [0, 16]");
  ScalarVolume out = v;
  std::vector<double> next(out.values.size());
  const int64_t stride[3] = {1, v.dims[0], v.dims[0] * v.dims[1]};
  for (int p = 0; p < passes; ++p)
    for (int a = 0; a < 3; ++a) {
      for (int64_t k = 0; k < v.dims[2]; ++k)
        for (int64_t j = 0; j < v.dims[1]; ++j)
          for (int64_t i = 0; i < v.dims[0]; ++i) {
            const int64_t idx[3] = {i, j, k};
            const int64_t o = i + v.dims[0] * (j + v.dims[1] * k);
            const int64_t lo = idx[a] > 0 ? o - stride[a] : o, hi = idx[a] + 1 < v.dims[a] ? o + stride[a] : o;
            next[o] = 0.25 * out.values[lo] + 0.5 * out.values[o] + 0.25 * out.values[hi];
          }
      out.values.swap(next);
    }
  return out;
}

}  // namespace hexref
