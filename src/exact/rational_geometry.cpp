#include "exact/rational_geometry.h"

#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/error.h"

namespace hexref::scaffold {

QPoint to_q(const Vec3& p) { return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)}; }
Vec3 to_double(const QPoint& p) {
  // mpq_get_d truncates; the nearest double goes through mpfr-free correction: compare both neighbours.
  auto nearest = [](const mpq_class& q) {
    double d = q.get_d();
    const double up = std::nextafter(d, HUGE_VAL), down = std::nextafter(d, -HUGE_VAL);
    mpq_class best = abs(q - mpq_class(d));
    for (double c : {up, down}) {
      const mpq_class e = abs(q - mpq_class(c));
      if (e < best) best = e, d = c;
    }
    return d;
  };
  return {nearest(p.x), nearest(p.y), nearest(p.z)};
}
QPoint operator+(const QPoint& a, const QPoint& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
QPoint operator-(const QPoint& a, const QPoint& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QPoint operator*(const mpq_class& s, const QPoint& a) { return {s * a.x, s * a.y, s * a.z}; }
mpq_class dot(const QPoint& a, const QPoint& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QPoint cross(const QPoint& a, const QPoint& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
bool operator==(const QPoint& a, const QPoint& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool lex_less(const QPoint& a, const QPoint& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}
Sign sign_of(const mpq_class& v) { return sign_of_int(sgn(v)); }
Sign orient(const QPoint& a, const QPoint& b, const QPoint& c, const QPoint& d) {
  return sign_of(dot(b - a, cross(c - a, d - a)));
}
QPoint vertex_average(const std::vector<QPoint>& points) {
  QPoint sum{0, 0, 0};
  for (const QPoint& p : points) sum = sum + p;
  return mpq_class(1, static_cast<unsigned long>(points.size())) * sum;
}

std::vector<QPlane> reversed(const std::vector<QPlane>& planes) {
  std::vector<QPlane> out;
  out.reserve(planes.size());
  for (const QPlane& q : planes) out.push_back({mpq_class(-1) * q.n, -q.d});
  return out;
}

QPlane bisector(const QPoint& a, const QPoint& b) { return {mpq_class(2) * (b - a), dot(b, b) - dot(a, a)}; }

QPlane box_plane(const Box3& box, int label) {
  const int k = -1 - label, axis = k / 2;
  const bool high = k % 2 == 1;
  QPoint n{0, 0, 0};
  mpq_class& c = axis == 0 ? n.x : (axis == 1 ? n.y : n.z);
  c = high ? 1 : -1;
  const double bound = high ? box.hi[axis] : box.lo[axis];
  return {n, high ? mpq_class(bound) : mpq_class(-bound)};
}

ConvexPolytope box_polytope(const Box3& b) {
  ConvexPolytope p;
  for (int i = 0; i < 8; ++i)  // VTK hex order
    p.vertices.push_back(to_q({(i == 1 || i == 2 || i == 5 || i == 6) ? b.hi.x : b.lo.x,
                               (i == 2 || i == 3 || i == 6 || i == 7) ? b.hi.y : b.lo.y, i >= 4 ? b.hi.z : b.lo.z}));
  p.faces = {{{0, 4, 7, 3}, -1}, {{1, 2, 6, 5}, -2}, {{0, 1, 5, 4}, -3},
             {{3, 7, 6, 2}, -4}, {{0, 3, 2, 1}, -5}, {{4, 5, 6, 7}, -6}};
  return p;
}

namespace {

// Negative / Positive when every point is certainly strictly inside / outside the plane by a double evaluation with
// a margin far above its rounding (each rational rounds with relative error 2^-53; the sum of 4 terms loses a few
// more ulps); nothing when not certain either way (the exact signs decide then).
std::optional<Sign> certain_side_of_all(const std::vector<QPoint>& points, const QPlane& plane) {
  const double nx = plane.n.x.get_d(), ny = plane.n.y.get_d(), nz = plane.n.z.get_d(), d = plane.d.get_d();
  bool all_in = true, all_out = true;
  for (const QPoint& p : points) {
    const double x = p.x.get_d(), y = p.y.get_d(), z = p.z.get_d();
    const double v = nx * x + ny * y + nz * z - d;
    const double margin = 1e-12 * (std::fabs(nx * x) + std::fabs(ny * y) + std::fabs(nz * z) + std::fabs(d)) + 1e-300;
    all_in &= v < -margin;
    all_out &= v > margin;
    if (!all_in && !all_out) return std::nullopt;
  }
  if (all_in) return Sign::Negative;
  if (all_out) return Sign::Positive;
  return std::nullopt;
}

}  // namespace

void clip(ConvexPolytope& poly, const QPlane& plane, int32_t label) {
  const std::optional<Sign> certain = certain_side_of_all(poly.vertices, plane);
  if (certain == Sign::Negative) return;
  if (certain == Sign::Positive) {
    poly = {};
    return;
  }
  const size_t nv = poly.vertices.size();
  std::vector<Sign> side(nv);
  bool any_in = false, any_out = false;
  for (size_t i = 0; i < nv; ++i) {
    side[i] = sign_of(plane.value(poly.vertices[i]));
    any_in |= side[i] == Sign::Negative;
    any_out |= side[i] == Sign::Positive;
  }
  if (!any_out) return;
  if (!any_in) {
    poly = {};
    return;
  }
  ConvexPolytope out;
  std::vector<int64_t> new_id(nv, -1);
  auto keep = [&](uint32_t v) {
    if (new_id[v] < 0) new_id[v] = static_cast<int64_t>(out.vertices.size()), out.vertices.push_back(poly.vertices[v]);
    return static_cast<uint32_t>(new_id[v]);
  };
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> crossing;
  auto cross_point = [&](uint32_t u, uint32_t w) {
    const auto key = std::minmax(u, w);
    auto it = crossing.find(key);
    if (it != crossing.end()) return it->second;
    const QPoint& a = poly.vertices[key.first];
    const QPoint& b = poly.vertices[key.second];
    const mpq_class fa = plane.value(a), fb = plane.value(b);
    const mpq_class t = fa / (fa - fb);
    const uint32_t id = static_cast<uint32_t>(out.vertices.size());
    out.vertices.push_back(a + t * (b - a));
    crossing.emplace(key, id);
    return id;
  };
  std::map<uint32_t, uint32_t> cut_next;  // directed edges of the new face
  std::vector<bool> on_plane;             // per new vertex id
  for (const auto& face : poly.faces) {
    std::vector<uint32_t> loop;
    std::vector<bool> loop_on;
    for (size_t i = 0; i < face.loop.size(); ++i) {
      const uint32_t u = face.loop[i], w = face.loop[(i + 1) % face.loop.size()];
      if (side[u] != Sign::Positive) loop.push_back(keep(u)), loop_on.push_back(side[u] == Sign::Zero);
      if (side[u] * side[w] == Sign::Negative) loop.push_back(cross_point(u, w)), loop_on.push_back(true);
    }
    size_t on_count = 0;
    for (bool b : loop_on) on_count += b;
    if (loop.size() < 3 || on_count == loop.size()) continue;  // only a touching edge or point remains
    for (size_t i = 0; i < loop.size(); ++i) {
      const size_t j = (i + 1) % loop.size();
      if (loop_on[i] && loop_on[j]) {
        if (!cut_next.emplace(loop[j], loop[i]).second)
          throw Error(ErrorKind::InvariantViolated, "polytope clip: the cut loop branches");
      }
    }
    out.faces.push_back({std::move(loop), face.label});
  }
  if (cut_next.size() >= 3) {
    ConvexPolytope::Face cap{{}, label};
    uint32_t v = cut_next.begin()->first;
    for (size_t steps = 0; steps <= cut_next.size(); ++steps) {
      cap.loop.push_back(v);
      auto it = cut_next.find(v);
      if (it == cut_next.end()) throw Error(ErrorKind::InvariantViolated, "polytope clip: the cut loop is open");
      v = it->second;
      if (v == cap.loop.front()) break;
    }
    if (v != cap.loop.front() || cap.loop.size() != cut_next.size())
      throw Error(ErrorKind::InvariantViolated, "polytope clip: the cut loop is not one cycle");
    out.faces.push_back(std::move(cap));
  }
  // Drop vertices no face uses (a kept vertex can lose all its faces only in a touching configuration).
  std::vector<int64_t> used(out.vertices.size(), -1);
  ConvexPolytope compact;
  for (auto& face : out.faces)
    for (uint32_t& v : face.loop) {
      if (used[v] < 0) used[v] = static_cast<int64_t>(compact.vertices.size()), compact.vertices.push_back(out.vertices[v]);
      v = static_cast<uint32_t>(used[v]);
    }
  compact.faces = std::move(out.faces);
  poly = std::move(compact);
}

mpq_class volume(const ConvexPolytope& poly) {
  mpq_class sum = 0;
  if (poly.empty()) return sum;
  const QPoint& o = poly.vertices[poly.faces[0].loop[0]];
  for (const auto& face : poly.faces)
    for (size_t i = 1; i + 1 < face.loop.size(); ++i) {
      const QPoint& a = poly.vertices[face.loop[0]];
      const QPoint& b = poly.vertices[face.loop[i]];
      const QPoint& c = poly.vertices[face.loop[i + 1]];
      sum += dot(a - o, cross(b - o, c - o));
    }
  return sum / 6;
}

std::vector<QPoint> clip_polygon(const std::vector<QPoint>& polygon, const QPlane& plane) {
  const std::optional<Sign> certain = certain_side_of_all(polygon, plane);
  if (certain == Sign::Negative) return polygon;
  if (certain == Sign::Positive) return {};
  std::vector<mpq_class> value;
  value.reserve(polygon.size());
  bool any_out = false;
  for (const QPoint& p : polygon) value.push_back(plane.value(p)), any_out |= sign_of(value.back()) == Sign::Positive;
  if (!any_out) return polygon;
  std::vector<QPoint> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const size_t j = (i + 1) % polygon.size();
    const Sign si = sign_of(value[i]), sj = sign_of(value[j]);
    if (si != Sign::Positive) out.push_back(polygon[i]);
    if (si * sj == Sign::Negative) {
      const mpq_class t = value[i] / (value[i] - value[j]);
      out.push_back(polygon[i] + t * (polygon[j] - polygon[i]));
    }
  }
  return out;
}

}  // namespace hexref::scaffold
