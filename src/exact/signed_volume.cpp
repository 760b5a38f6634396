#include "exact/signed_volume.h"

namespace hexref {

mpq_class exact_signed_volume(const SurfaceMesh& mesh) {
  mpq_class sum = 0;
  for (const Tri& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const mpq_class ax(a.x), ay(a.y), az(a.z), bx(b.x), by(b.y), bz(b.z), cx(c.x), cy(c.y), cz(c.z);
    sum += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  sum /= 6;
  return sum;
}

double signed_volume(const SurfaceMesh& mesh) { return exact_signed_volume(mesh).get_d(); }

}  // namespace hexref
