#include "quality/jacobian.h"

#include "core/huge_pages.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>

#include "exact/predicates.h"

namespace hexref {

namespace {

// The centre's principal axes.
std::array<Vec3, 3> sample_frames_centre(const HexPoints& x) {
  return {(x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]),
          (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]),
          (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3])};
}

// The three edge vectors of the 9 samples: 8 corners, then the centre's principal axes.
std::array<std::array<Vec3, 3>, 9> sample_frames(const HexPoints& x) {
  std::array<std::array<Vec3, 3>, 9> f;
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    f[c] = {x[n[0]] - x[c], x[n[1]] - x[c], x[n[2]] - x[c]};
  }
  f[8] = sample_frames_centre(x);
  return f;
}

}  // namespace

HexPoints hex_points(const HexMesh& mesh, size_t e) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x[i] = mesh.vertices[mesh.hexes[e][i]];
  return x;
}

std::array<double, 9> jacobian_determinants(const HexPoints& x) {
  std::array<double, 9> d;
  const auto f = sample_frames(x);
  for (int s = 0; s < 9; ++s) d[s] = dot(f[s][0], cross(f[s][1], f[s][2]));
  return d;
}

namespace {

// For corner c's k-th frame vector x[n] - x[c]: the index of its edge in kHexEdges, and whether that edge runs
// c -> n (else it is n -> c and the vector is the edge's negation).
struct FrameEdge {
  int edge = 0;
  bool forward = true;
};
constexpr std::array<std::array<FrameEdge, 3>, 8> frame_edges() {
  std::array<std::array<FrameEdge, 3>, 8> t{};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 12; ++i) {
        if (kHexEdges[i][0] == c && kHexEdges[i][1] == kCornerNeighbours[c][k]) t[c][k] = {i, true};
        if (kHexEdges[i][1] == c && kHexEdges[i][0] == kCornerNeighbours[c][k]) t[c][k] = {i, false};
      }
  return t;
}
constexpr auto kFrameEdges = frame_edges();

}  // namespace

// Each edge vector and length is computed once (12 square roots for the corners, not 24). Bitwise the same as
// building every frame from the corners: a - b is exactly -(b - a), and a vector and its negation have the same norm.
namespace {

struct HexEdges {
  std::array<Vec3, 12> edge;
  std::array<double, 12> length;
};
HexEdges hex_edges(const HexPoints& x) {
  HexEdges h;
  for (int i = 0; i < 12; ++i) {
    h.edge[i] = x[kHexEdges[i][1]] - x[kHexEdges[i][0]];
    h.length[i] = norm(h.edge[i]);
  }
  return h;
}
// Corner c's frame (x[n] - x[c] for its neighbours n) and the product of its 3 lengths.
std::array<Vec3, 3> corner_frame(const HexEdges& h, int c, double& lengths) {
  std::array<Vec3, 3> e;
  for (int k = 0; k < 3; ++k) {
    const FrameEdge& f = kFrameEdges[c][k];
    e[k] = f.forward ? h.edge[f.edge] : Vec3{-h.edge[f.edge].x, -h.edge[f.edge].y, -h.edge[f.edge].z};
    lengths = k == 0 ? h.length[f.edge] : lengths * h.length[f.edge];
  }
  return e;
}
double determinant(const std::array<Vec3, 3>& e) { return dot(e[0], cross(e[1], e[2])); }
// ||J||_F ||J^-1||_F / 3 of a frame with det > 0: ||J^-1||_F = ||adj J||_F / det, the adjugate's rows being the
// pairwise cross products.
double frame_condition(const std::array<Vec3, 3>& e, double det) {
  const double jf2 = dot(e[0], e[0]) + dot(e[1], e[1]) + dot(e[2], e[2]);
  const Vec3 c1 = cross(e[1], e[2]), c2 = cross(e[2], e[0]), c3 = cross(e[0], e[1]);
  const double af2 = dot(c1, c1) + dot(c2, c2) + dot(c3, c3);
  return std::sqrt(jf2 * af2) / det / 3;
}
double longest_over_shortest(const std::array<double, 12>& length) {
  double lo = INFINITY, hi = 0;
  for (double l : length) {
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  return lo > 0 ? hi / lo : INFINITY;
}

}  // namespace

std::array<double, 9> scaled_jacobian_samples(const HexPoints& x) {
  std::array<double, 9> out;
  const HexEdges h = hex_edges(x);
  for (int c = 0; c < 8; ++c) {
    double l = 1;
    const auto e = corner_frame(h, c, l);
    out[c] = l > 0 ? determinant(e) / l : -1;  // a collapsed edge: degenerate
  }
  const auto centre = sample_frames_centre(x);
  const double l = norm(centre[0]) * norm(centre[1]) * norm(centre[2]);
  out[8] = l > 0 ? determinant(centre) / l : -1;  // a collapsed axis: degenerate
  return out;
}

double scaled_jacobian(const HexPoints& x) {
  double best = 1;
  for (double s : scaled_jacobian_samples(x)) best = std::min(best, s);
  return std::max(best, -1.0);
}

double condition_number(const HexPoints& x) {
  double worst = 1;
  for (const auto& e : sample_frames(x)) {
    const double det = determinant(e);
    if (!(det > 0)) return INFINITY;
    worst = std::max(worst, frame_condition(e, det));
  }
  return worst;
}

double edge_ratio(const HexPoints& x) {
  std::array<double, 12> length;
  for (int i = 0; i < 12; ++i) length[i] = norm(x[kHexEdges[i][1]] - x[kHexEdges[i][0]]);
  return longest_over_shortest(length);
}

// The three above on shared edges and frames, each sample's steps in the same order: bitwise their values.
HexShape hex_shape(const HexPoints& x) {
  const HexEdges h = hex_edges(x);
  HexShape s{1, 1, longest_over_shortest(h.length)};
  bool collapsed = false, inverted = false;  // scaled Jacobian -1, condition +infinity
  auto sample = [&](const std::array<Vec3, 3>& e, double lengths) {
    const double det = determinant(e);
    if (!(lengths > 0)) collapsed = true;
    if (!collapsed) s.scaled_jacobian = std::min(s.scaled_jacobian, det / lengths);
    if (!(det > 0)) inverted = true;
    if (!inverted) s.condition = std::max(s.condition, frame_condition(e, det));
  };
  for (int c = 0; c < 8; ++c) {
    double l = 1;
    const auto e = corner_frame(h, c, l);
    sample(e, l);
  }
  const auto centre = sample_frames_centre(x);
  sample(centre, norm(centre[0]) * norm(centre[1]) * norm(centre[2]));
  s.scaled_jacobian = collapsed ? -1 : std::max(s.scaled_jacobian, -1.0);
  if (inverted) s.condition = INFINITY;
  return s;
}

bool corners_positive_exact(const HexPoints& x) {
  for (int c = 0; c < 8; ++c) {
    const auto& n = kCornerNeighbours[c];
    if (exact::orient3d(x[c], x[n[0]], x[n[1]], x[n[2]]) != Sign::Positive) return false;
  }
  return true;
}

double scaled_jacobian(const HexMesh& mesh, size_t e) { return scaled_jacobian(hex_points(mesh, e)); }
double condition_number(const HexMesh& mesh, size_t e) { return condition_number(hex_points(mesh, e)); }

double minimum_scaled_jacobian(const HexMesh& mesh) {
  std::vector<double> q(mesh.hexes.size());
  parallel_for(size_t(0), mesh.hexes.size(), [&](size_t e) { q[e] = scaled_jacobian(hex_points(mesh, e)); });
  return q.empty() ? 1.0 : *std::min_element(q.begin(), q.end());
}

namespace {

bool ids_valid(const HexMesh& mesh, const Hex& h) {
  for (uint32_t v : h)
    if (v >= mesh.vertices.size()) return false;
  return true;
}

}  // namespace

HexCertificates certify_hexes(const HexMesh& mesh) {
  const size_t n = mesh.hexes.size();
  HexCertificates c;
  resize_huge(c.validity, n);
  resize_huge(c.distortion, n);
  parallel_for(IndexRange(0, n, 1024), [&](const IndexRange& r) {
    for (size_t e = r.begin(); e != r.end(); ++e) {
      if (!ids_valid(mesh, mesh.hexes[e])) { c.validity[e] = kMissingVertex; continue; }
      const exact::HexCertificate cert = exact::certify_hex(hex_points(mesh, e));
      c.validity[e] = static_cast<int8_t>(cert.validity);
      c.distortion[e] = cert.distortion;
    }
  });
  return c;
}

JacobianSummary summarize_jacobians(const HexMesh& mesh, const HexCertificates& certificates) {
  const size_t n = mesh.hexes.size();
  std::vector<double> sj, cond, ratio;
  for (auto* v : {&sj, &cond, &ratio}) resize_huge(*v, n);
  parallel_for(size_t(0), n, [&](size_t e) {
    if (certificates.validity[e] == kMissingVertex) { sj[e] = -1, cond[e] = ratio[e] = INFINITY; return; }
    const HexShape shape = hex_shape(hex_points(mesh, e));
    sj[e] = shape.scaled_jacobian, cond[e] = shape.condition, ratio[e] = shape.edge_ratio;
  });
  JacobianSummary s;
  double sum = 0;  // summed in index order: deterministic for any thread count
  for (size_t e = 0; e < n; ++e) {
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, sj[e]);
    s.max_condition = std::max(s.max_condition, cond[e]);
    s.max_edge_ratio = std::max(s.max_edge_ratio, ratio[e]);
    s.min_distortion = std::min(s.min_distortion, certificates.distortion[e]);
    sum += sj[e];
    switch (certificates.validity[e]) {
      case static_cast<int8_t>(exact::HexValidity::Valid): ++s.valid; break;
      case static_cast<int8_t>(exact::HexValidity::InvalidCorner): ++s.invalid_corner; break;
      case static_cast<int8_t>(exact::HexValidity::InvalidInterior): ++s.invalid_interior; break;
      default: ++s.degenerate; break;  // degenerate, or a missing vertex
    }
    if (sj[e] < 0) ++s.below_zero;
    else ++s.histogram[std::min(9, static_cast<int>(sj[e] * 10))];
  }
  s.inverted = static_cast<int64_t>(n) - s.valid;
  if (n) s.mean_scaled_jacobian = sum / n;
  return s;
}

JacobianSummary summarize_jacobians(const HexMesh& mesh) { return summarize_jacobians(mesh, certify_hexes(mesh)); }

std::vector<double> scaled_jacobians(const HexMesh& mesh) {
  std::vector<double> sj(mesh.hexes.size());
  parallel_for(size_t(0), sj.size(), [&](size_t e) {
    sj[e] = ids_valid(mesh, mesh.hexes[e]) ? scaled_jacobian(hex_points(mesh, e)) : -1;
  });
  return sj;
}

ScaledJacobianStats scaled_jacobian_stats(const HexMesh& mesh) {
  const size_t n = mesh.hexes.size();
  const std::vector<double> sj = scaled_jacobians(mesh);
  ScaledJacobianStats s;
  double sum = 0;  // in index order, as summarize_jacobians
  for (double q : sj) s.min = std::min(s.min, q), sum += q;
  if (n) s.mean = sum / n;
  return s;
}

}  // namespace hexref
