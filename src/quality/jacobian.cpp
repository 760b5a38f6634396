#include "quality/jacobian.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "exact/predicates.h"

namespace hexref {

double scaled_jacobian(const HexMesh& mesh, size_t e) {
  const Hex& h = mesh.hexes[e];
  double best = 1;
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    const Vec3 x = mesh.vertices[h[c]];
    const Vec3 a = mesh.vertices[h[n[0]]] - x, b = mesh.vertices[h[n[1]]] - x, d = mesh.vertices[h[n[2]]] - x;
    const double l = norm(a) * norm(b) * norm(d);
    best = std::min(best, l > 0 ? dot(a, cross(b, d)) / l : -1.0);
  }
  return best;
}

double condition_number(const HexMesh& mesh, size_t e) {
  const Hex& h = mesh.hexes[e];
  double worst = 1;
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    const Vec3 x = mesh.vertices[h[c]];
    const Vec3 a = mesh.vertices[h[n[0]]] - x, b = mesh.vertices[h[n[1]]] - x, d = mesh.vertices[h[n[2]]] - x;
    const double det = dot(a, cross(b, d));
    if (!(det > 0)) return INFINITY;
    // ||J^-1||_F = ||adj(J)||_F / det, the adjugate's rows being the pairwise cross products.
    const double jf2 = dot(a, a) + dot(b, b) + dot(d, d);
    const Vec3 c1 = cross(b, d), c2 = cross(d, a), c3 = cross(a, b);
    const double af2 = dot(c1, c1) + dot(c2, c2) + dot(c3, c3);
    worst = std::max(worst, std::sqrt(jf2 * af2) / det / 3);
  }
  return worst;
}

namespace {
bool any_nonpositive_corner(const HexMesh& mesh, size_t e) {
  const Hex& h = mesh.hexes[e];
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    if (exact::orient3d(mesh.vertices[h[c]], mesh.vertices[h[n[0]]], mesh.vertices[h[n[1]]], mesh.vertices[h[n[2]]]) !=
        Sign::Positive)
      return true;
  }
  return false;
}

// inverted(e) decides whether hex e counts as inverted; evaluated in parallel with the scaled Jacobian.
template <class Inverted>
JacobianSummary summarize(const HexMesh& mesh, Inverted inverted) {
  JacobianSummary s;
  const size_t n = mesh.hexes.size();
  std::vector<double> q(n), condition(n);
  std::vector<uint8_t> bad(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 2048), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t e = r.begin(); e != r.end(); ++e) {
      q[e] = scaled_jacobian(mesh, e);
      condition[e] = condition_number(mesh, e);
      bad[e] = inverted(e);
    }
  });
  double sum = 0;  // in hex order, as the serial loop summed
  for (size_t e = 0; e < n; ++e) {
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, q[e]);
    s.max_condition = std::max(s.max_condition, condition[e]);
    sum += q[e];
    s.inverted += bad[e];
  }
  if (n) s.mean_scaled_jacobian = sum / n;
  return s;
}
}  // namespace

JacobianSummary summarize_jacobians(const HexMesh& mesh) {
  return summarize(mesh, [&](size_t e) { return any_nonpositive_corner(mesh, e); });
}

JacobianSummary summarize_jacobians(const HexMesh& mesh, const std::vector<int8_t>& bad_corner) {
  return summarize(mesh, [&](size_t e) { return bad_corner[e] >= 0 && bad_corner[e] < 8; });
}

}  // namespace hexref
