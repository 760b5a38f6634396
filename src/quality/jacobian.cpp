#include "quality/jacobian.h"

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

JacobianSummary summarize_jacobians(const HexMesh& mesh) {
  JacobianSummary s;
  double sum = 0;
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    const double q = scaled_jacobian(mesh, e);
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, q);
    s.max_condition = std::max(s.max_condition, condition_number(mesh, e));
    sum += q;
    const Hex& h = mesh.hexes[e];
    for (int c = 0; c < 8; ++c) {
      const auto& n = kCornerNeighbours[c];
      if (exact::orient3d(mesh.vertices[h[c]], mesh.vertices[h[n[0]]], mesh.vertices[h[n[1]]], mesh.vertices[h[n[2]]]) !=
          Sign::Positive) {
        ++s.inverted;
        break;
      }
    }
  }
  if (!mesh.hexes.empty()) s.mean_scaled_jacobian = sum / mesh.hexes.size();
  return s;
}

}  // namespace hexref
