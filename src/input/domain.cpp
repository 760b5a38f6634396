#include "input/domain.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace hexref {

Box3 domain_from_margin(const std::vector<SurfaceObject>& objects, double margin) {
  if (!std::isfinite(margin) || !(margin > 0))
    throw Error(ErrorKind::BadOption, "domain margin must be a finite number > 0");
  bool any = false;
  Box3 box;
  for (const SurfaceObject& o : objects)
    for (const Vec3& p : o.mesh.vertices) {
      if (!any) box = {p, p};
      any = true;
      for (int k = 0; k < 3; ++k) {
        box.lo[k] = std::fmin(box.lo[k], p[k]);
        box.hi[k] = std::fmax(box.hi[k], p[k]);
      }
    }
  if (!any) throw Error(ErrorKind::EmptyInput, "no vertices to bound");
  const double grow = margin * box.longest_side();
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::fmin(box.lo[k] - grow, std::nextafter(box.lo[k], -INFINITY));
    box.hi[k] = std::fmax(box.hi[k] + grow, std::nextafter(box.hi[k], INFINITY));
  }
  return box;
}

Box3 parse_domain(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Error(ErrorKind::BadOption, "bad domain '" + text + "': " + why + " (expected x0,y0,z0,x1,y1,z1)");
  };
  double v[6];
  size_t pos = 0;
  // A seventh field stays inside the sixth and fails its parse.
  for (int i = 0; i < 6; ++i) {
    const size_t end = i < 5 ? text.find(',', pos) : text.size();
    if (end == std::string::npos) throw bad("expected 6 comma-separated numbers");
    const std::string field = text.substr(pos, end - pos);
    const char* s = field.c_str();
    char* stop = nullptr;
    v[i] = std::strtod(s, &stop);
    while (*stop == ' ' || *stop == '\t') ++stop;
    if (stop == s || *stop != '\0' || field.find_first_not_of(" \t") == std::string::npos)
      throw bad("'" + field + "' is not a number");
    if (!std::isfinite(v[i])) throw bad("'" + field + "' is not finite");
    pos = end + 1;
  }
  Box3 box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  for (int k = 0; k < 3; ++k)
    if (!(box.lo[k] < box.hi[k])) throw bad("lower corner must be below upper corner on every axis");
  return box;
}

Box3 cube_around(const Box3& b) {
  const double side = b.longest_side();
  Box3 c;
  for (int i = 0; i < 3; ++i) {
    const double mid = 0.5 * (b.lo[i] + b.hi[i]);
    c.lo[i] = std::fmin(mid - 0.5 * side, b.lo[i]);
    c.hi[i] = std::fmax(mid + 0.5 * side, b.hi[i]);
  }
  return c;
}

}  // namespace hexref
