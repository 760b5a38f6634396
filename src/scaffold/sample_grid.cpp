#include "scaffold/sample_grid.h"

#include <algorithm>
#include <cmath>

namespace hexref::scaffold {

PointGrid::PointGrid(const std::vector<Vec3>& points, const Box3& bounds) : points_(points), bounds_(bounds) {
  n_ = std::clamp(static_cast<int>(std::cbrt(points.size() / 2.0)), 1, 128);
  cell_ = bounds.longest_side() / n_;
  if (!(cell_ > 0)) cell_ = 1;
  buckets_.resize(static_cast<size_t>(n_) * n_ * n_);
  for (uint32_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    buckets_[(static_cast<size_t>(coord(p.x, 0)) * n_ + coord(p.y, 1)) * n_ + coord(p.z, 2)].push_back(i);
  }
}

int PointGrid::coord(double v, int axis) const {
  const double t = std::floor((v - bounds_.lo[axis]) / cell_);
  return static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n_ - 1)));
}

std::vector<uint32_t> PointGrid::within(const Vec3& q, double r) const {
  const double wide = r * (1 + 1e-9) + 1e-300;
  std::vector<uint32_t> out;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = coord(q[a] - wide, a), hi[a] = coord(q[a] + wide, a);
  for (int i = lo[0]; i <= hi[0]; ++i)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (uint32_t p : buckets_[(static_cast<size_t>(i) * n_ + j) * n_ + k])
          if (norm(points_[p] - q) <= wide) out.push_back(p);
  return out;
}

}  // namespace hexref::scaffold
