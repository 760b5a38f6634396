#include "levelset/analytic.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"

namespace hexref {

namespace {

using Params = std::map<std::string, double>;

Params parse_params(const std::string& spec, const std::string& text, const Params& defaults) {
  Params p = defaults;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos || !defaults.count(key))
      throw Error(ErrorKind::BadOption, "--level-set " + spec + ": unknown parameter '" + key + "'");
    char* end = nullptr;
    const double v = std::strtod(item.c_str() + eq + 1, &end);
    if (eq + 1 == item.size() || *end != '\0' || !std::isfinite(v))
      throw Error(ErrorKind::BadOption, "--level-set " + spec + ": '" + item + "' needs a finite number");
    p[key] = v;
  }
  return p;
}

std::string describe(const std::string& name, const Params& p) {
  std::ostringstream s;
  s << name;
  char sep = ':';
  for (const auto& [k, v] : p) {
    s << sep << k << '=' << v;
    sep = ',';
  }
  return s.str();
}

void require(bool ok, const std::string& spec, const std::string& what) {
  if (!ok) throw Error(ErrorKind::BadOption, "--level-set " + spec + ": " + what);
}

Box3 grown(Box3 b, double margin) { return {b.lo - Vec3{margin, margin, margin}, b.hi + Vec3{margin, margin, margin}}; }

}  // namespace

std::string level_set_names() {
  return "sphere:r=1 | torus:R=1,r=0.35 | two-blobs:r=0.6,d=1.5 | ellipsoids:n=3,a=0.5,b=0.3,c=0.2 | gyroid:cells=1,t=0";
}

AnalyticLevelSet make_level_set(const std::string& spec) {
  const size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  AnalyticLevelSet ls;
  if (name == "sphere") {
    const Params p = parse_params(spec, rest, {{"r", 1}});
    const double r = p.at("r");
    require(r > 0, spec, "r must be positive");
    ls.field = [r](const Vec3& x) { return r - norm(x); };
    ls.box = grown({{-r, -r, -r}, {r, r, r}}, 0.2 * r);
    ls.volume = 4.0 / 3.0 * M_PI * r * r * r;
    ls.components = 1;
    ls.genus = 0;
    ls.name = describe(name, p);
  } else if (name == "torus") {
    const Params p = parse_params(spec, rest, {{"R", 1}, {"r", 0.35}});
    const double R = p.at("R"), r = p.at("r");
    require(r > 0 && R > r, spec, "needs R > r > 0");
    ls.field = [R, r](const Vec3& x) {
      const double q = std::hypot(x.x, x.y) - R;
      return r - std::hypot(q, x.z);
    };
    ls.box = grown({{-R - r, -R - r, -r}, {R + r, R + r, r}}, 0.2 * r + 0.05 * R);
    ls.volume = 2 * M_PI * M_PI * R * r * r;
    ls.components = 1;
    ls.genus = 1;
    ls.name = describe(name, p);
  } else if (name == "two-blobs") {
    const Params p = parse_params(spec, rest, {{"r", 0.6}, {"d", 1.5}});
    const double r = p.at("r"), d = p.at("d");
    require(r > 0 && d > 2 * r, spec, "needs d > 2 r > 0 (disjoint blobs)");
    const Vec3 c0{-d / 2, 0, 0}, c1{d / 2, 0, 0};
    ls.field = [r, c0, c1](const Vec3& x) { return r - std::fmin(norm(x - c0), norm(x - c1)); };
    ls.box = grown({{-d / 2 - r, -r, -r}, {d / 2 + r, r, r}}, 0.2 * r);
    ls.volume = 2 * 4.0 / 3.0 * M_PI * r * r * r;
    ls.components = 2;
    ls.genus = 0;
    ls.name = describe(name, p);
  } else if (name == "ellipsoids") {
    const Params p = parse_params(spec, rest, {{"n", 3}, {"a", 0.5}, {"b", 0.3}, {"c", 0.2}});
    const double a = p.at("a"), b = p.at("b"), c = p.at("c");
    const int n = static_cast<int>(p.at("n"));
    require(n >= 1 && n <= 8 && n == p.at("n"), spec, "n must be an integer in [1, 8]");
    require(a > 0 && b > 0 && c > 0, spec, "semi-axes must be positive");
    const double step = 2.5 * a;  // centres along x; gaps of half a semi-axis a
    ls.field = [n, a, b, c, step](const Vec3& x) {
      double best = -1e300;
      for (int i = 0; i < n; ++i) {
        const Vec3 d = x - Vec3{(i - (n - 1) / 2.0) * step, 0, 0};
        const double q = std::sqrt(d.x * d.x / (a * a) + d.y * d.y / (b * b) + d.z * d.z / (c * c));
        best = std::fmax(best, (1 - q) * std::fmin(a, std::fmin(b, c)));  // roughly a distance near the surface
      }
      return best;
    };
    const double half = (n - 1) / 2.0 * step + a;
    ls.box = grown({{-half, -b, -c}, {half, b, c}}, 0.2 * std::fmax(b, c));
    ls.volume = n * 4.0 / 3.0 * M_PI * a * b * c;
    ls.components = n;
    ls.genus = 0;
    ls.name = describe(name, p);
  } else if (name == "gyroid") {
    const Params p = parse_params(spec, rest, {{"cells", 1}, {"t", 0}});
    const double cells = p.at("cells"), t = p.at("t");
    require(cells >= 1 && cells <= 4 && cells == std::floor(cells), spec, "cells must be an integer in [1, 4]");
    require(std::fabs(t) < 1.4, spec, "|t| must be below 1.4 (the gyroid function's range is about +-1.5)");
    ls.field = [](const Vec3& x) {
      return std::sin(x.x) * std::cos(x.y) + std::sin(x.y) * std::cos(x.z) + std::sin(x.z) * std::cos(x.x);
    };
    const double L = 2 * M_PI * cells;
    ls.box = {{0, 0, 0}, {L, L, L}};
    ls.iso = t;
    ls.volume = t == 0 ? L * L * L / 2 : 0;  // at t = 0 the two sides are congruent
    ls.components = -1;
    ls.genus = -1;
    ls.name = describe(name, p);
  } else {
    throw Error(ErrorKind::BadOption, "--level-set: unknown level set '" + name + "' (" + level_set_names() + ")");
  }
  return ls;
}

ScalarVolume sample_level_set(const AnalyticLevelSet& ls, int resolution) {
  if (resolution < 4 || resolution > 1024) throw Error(ErrorKind::BadOption, "--resolution must be in [4, 1024]");
  const Vec3 size = ls.box.size();
  const double h = ls.box.longest_side() / (resolution - 1);
  ScalarVolume v;
  for (int a = 0; a < 3; ++a) {
    v.dims[a] = static_cast<int64_t>(std::ceil(size[a] / h - 1e-9)) + 1;
    v.spacing[a] = h;
    // Centred: the grid covers the box, overhanging equally on both sides.
    v.origin[a] = ls.box.lo[a] - 0.5 * ((v.dims[a] - 1) * h - size[a]);
  }
  v.values.resize(static_cast<size_t>(v.count()));
  for (int64_t k = 0; k < v.dims[2]; ++k)
    for (int64_t j = 0; j < v.dims[1]; ++j)
      for (int64_t i = 0; i < v.dims[0]; ++i)
        v.values[i + v.dims[0] * (j + v.dims[1] * k)] = ls.field(v.point(i, j, k));
  v.source = ls.name;
  v.format = "analytic";
  return v;
}

}  // namespace hexref
