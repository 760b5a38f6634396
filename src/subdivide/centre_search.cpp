#include "subdivide/centre_search.h"

#include <cmath>
#include <limits>

namespace hexref {

namespace {

struct Affine {  // D(c) = value0 + gradient . c
  Vec3 gradient;
  double value0 = 0;
  double at(const Vec3& c) const { return value0 + dot(gradient, c); }
};

double corner_det(const std::vector<Vec3>& x, const Hex& h, int k) {
  const auto& n = kCornerNeighbours[k];
  return dot(x[h[n[0]]] - x[h[k]], cross(x[h[n[1]]] - x[h[k]], x[h[n[2]]] - x[h[k]]));
}

}  // namespace

double search_centre(const std::vector<Hex>& hexes, std::vector<Vec3>& x, uint32_t centre) {
  const Vec3 start = x[centre];
  // Collect the corners whose determinant involves the centre, as affine functions (exact up to rounding,
  // recovered by evaluation at the start point and at unit offsets scaled to the piece size).
  double size = 0;
  for (const Hex& h : hexes)
    for (uint32_t v : h) size = std::max(size, norm(x[v] - start));
  if (size == 0) return -1;
  std::vector<Affine> constraints;
  for (const Hex& h : hexes)
    for (int k = 0; k < 8; ++k) {
      bool involves = h[k] == centre;
      for (int j : kCornerNeighbours[k]) involves |= h[j] == centre;
      if (!involves) continue;
      Affine a;
      x[centre] = start;
      const double d0 = corner_det(x, h, k);
      for (int axis = 0; axis < 3; ++axis) {
        Vec3 p = start;
        p[axis] += size;
        x[centre] = p;
        a.gradient[axis] = (corner_det(x, h, k) - d0) / size;
      }
      const double g = norm(a.gradient);
      if (g == 0) continue;
      a.gradient = (1 / g) * a.gradient;
      a.value0 = (d0 - dot(a.gradient, start) * g) / g;  // normalised: distance-like units
      constraints.push_back(a);
    }
  auto worst = [&](const Vec3& c, size_t& arg) {
    double m = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < constraints.size(); ++i)
      if (const double v = constraints[i].at(c); v < m) { m = v; arg = i; }
    return m;
  };
  Vec3 best = start;
  size_t arg = 0;
  double best_value = worst(best, arg);
  double step = 0.25 * size;
  for (int iteration = 0; iteration < 400 && step > 1e-9 * size; ++iteration) {
    // Ascend along the sum of the gradients of the nearly active constraints, so that a ridge between two
    // constraints is followed instead of zig-zagged across.
    Vec3 direction;
    for (const Affine& a : constraints)
      if (a.at(best) < best_value + step) direction += a.gradient;
    if (norm(direction) < 1e-12) direction = constraints[arg].gradient;
    direction = (1 / norm(direction)) * direction;
    const Vec3 trial = best + step * direction;
    size_t trial_arg = 0;
    const double v = worst(trial, trial_arg);
    if (v > best_value) {
      best = trial;
      best_value = v;
      arg = trial_arg;
    } else {
      step *= 0.5;
    }
  }
  x[centre] = best;
  return best_value;
}

}  // namespace hexref
