// A uniform bucket grid over points, for "which points lie within r of q" queries (candidate generation only:
// every answer is a superset, and the decision on each candidate is exact elsewhere).
// Arithmetic: double, with the query radius widened so that rounding can only add candidates.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace hexref::scaffold {

class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& points, const Box3& bounds);
  // Indices of the points within distance r of q (a superset: the radius is widened by a relative 1e-9).
  std::vector<uint32_t> within(const Vec3& q, double r) const;

 private:
  const std::vector<Vec3>& points_;
  Box3 bounds_;
  int n_ = 1;
  double cell_ = 1;
  std::vector<std::vector<uint32_t>> buckets_;
  int coord(double v, int axis) const;
};

}  // namespace hexref::scaffold
