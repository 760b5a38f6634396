#include "input/domain.h"

#include <cmath>

#include "core/error.h"

namespace hexref {

namespace {
std::vector<const SurfaceMesh*> meshes_of(const std::vector<SurfaceObject>& objects) {
  std::vector<const SurfaceMesh*> meshes;
  for (const SurfaceObject& o : objects) meshes.push_back(&o.mesh);
  return meshes;
}
}  // namespace

Box3 domain_from_margin(const std::vector<SurfaceObject>& objects, double margin) {
  return domain_from_margin(meshes_of(objects), margin);
}

Box3 domain_from_margin(const std::vector<const SurfaceMesh*>& surfaces, double margin) {
  if (!std::isfinite(margin) || !(margin > 0))
    throw Error(ErrorKind::BadOption, "domain margin must be a finite number > 0");
  bool any = false;
  Box3 box;
  for (const SurfaceMesh* s : surfaces)
    for (const Vec3& p : s->vertices) {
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

Box3 choose_domain(const std::vector<const SurfaceMesh*>& surfaces, const std::optional<Box3>& given, double margin) {
  return given ? *given : cube_around(domain_from_margin(surfaces, margin));
}

Box3 choose_domain(const std::vector<SurfaceObject>& objects, const std::optional<Box3>& given, double margin) {
  return choose_domain(meshes_of(objects), given, margin);
}

}  // namespace hexref
