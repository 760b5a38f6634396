#include "octree/surface_index.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "octree/triangle_octree.h"

namespace hexref {

namespace {

Box3 bounds_of(const SurfaceMesh& m) {
  Box3 b{m.vertices.front(), m.vertices.front()};
  for (const Vec3& p : m.vertices)
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], p[i]);
      b.hi[i] = std::max(b.hi[i], p[i]);
    }
  return b;
}

bool box_contains(const Box3& b, const Vec3& p) {
  return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z;
}

bool boxes_meet(const Box3& a, const Box3& b) {
  for (int i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return false;
  return true;
}

// Floating-point segment/triangle intersection parameter (Moller-Trumbore), or NaN. The parameter does not
// depend on the triangle's orientation, so it is evaluated on the corners in lexicographic order: the same
// bits (and the same hit or miss at an edge) for any order of the corners.
double segment_hit(const Vec3& a, const Vec3& b, Vec3 p0, Vec3 p1, Vec3 p2) {
  if (lex_less(p1, p0)) std::swap(p0, p1);
  if (lex_less(p2, p1)) std::swap(p1, p2);
  if (lex_less(p1, p0)) std::swap(p0, p1);
  const Vec3 d = b - a, e1 = p1 - p0, e2 = p2 - p0;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  if (det == 0) return NAN;
  const double inv = 1 / det;
  const Vec3 s = a - p0;
  const double u = inv * dot(s, h);
  if (u < 0 || u > 1) return NAN;
  const Vec3 q = cross(s, e1);
  const double v = inv * dot(d, q);
  if (v < 0 || u + v > 1) return NAN;
  const double t = inv * dot(e2, q);
  return (t >= 0 && t <= 1) ? t : NAN;
}

}  // namespace

SurfaceIndex::SurfaceIndex(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth,
                           const Box3& domain, int max_depth)
    : depth_(nesting_depth) {
  for (const SurfaceObject& o : objects) {
    octrees_.push_back(std::make_unique<TriangleOctree>(o.mesh, domain, max_depth));
    bounds_.push_back(bounds_of(o.mesh));
  }
  // The parent of object k: the deepest object that contains it (exact, through one of its vertices).
  parent_.assign(objects.size(), 0);
  for (size_t k = 0; k < objects.size(); ++k) {
    int best = -1;
    for (size_t j = 0; j < objects.size(); ++j) {
      if (j == k || !box_contains(bounds_[j], objects[k].mesh.vertices.front())) continue;
      if (octrees_[j]->side(objects[k].mesh.vertices.front()) == Sign::Negative &&
          (best < 0 || depth_[j] > depth_[best]))
        best = static_cast<int>(j);
    }
    parent_[k] = best + 1;
  }
}

SurfaceIndex::~SurfaceIndex() = default;

int SurfaceIndex::region_of(const Vec3& p) const {
  int best = -1;
  for (size_t k = 0; k < octrees_.size(); ++k) {
    if (!box_contains(bounds_[k], p)) continue;
    if ((best < 0 || depth_[k] > depth_[best]) && octrees_[k]->side(p) == Sign::Negative) best = static_cast<int>(k);
  }
  return best + 1;
}

void SurfaceIndex::objects_meeting_box(const Box3& box, std::vector<int>& out) const {
  out.clear();
  for (size_t k = 0; k < octrees_.size(); ++k)
    if (boxes_meet(bounds_[k], box) && octrees_[k]->any_triangle_meets_box(box)) out.push_back(static_cast<int>(k));
}

bool SurfaceIndex::any_meets_box(const Box3& box) const {
  for (size_t k = 0; k < octrees_.size(); ++k)
    if (boxes_meet(bounds_[k], box) && octrees_[k]->any_triangle_meets_box(box)) return true;
  return false;
}

Sign SurfaceIndex::compare_distance(const Vec3& p, double w) const {
  Sign result = Sign::Positive;
  for (const auto& tree : octrees_) {
    const Sign s = tree->compare_distance_to_surface(p, w);
    if (s == Sign::Negative) return s;
    if (s == Sign::Zero) result = s;
  }
  return result;
}

double SurfaceIndex::distance(const Vec3& p) const {
  double best = INFINITY;
  for (const auto& tree : octrees_) best = std::min(best, tree->nearest(p).squared_distance);
  return std::sqrt(best);
}

double SurfaceIndex::distance_to_object(int object, const Vec3& p) const {
  return std::sqrt(octrees_[object]->nearest(p).squared_distance);
}

std::vector<double> SurfaceIndex::crossings(int object, const Vec3& a, const Vec3& b) const {
  Box3 box{a, a};
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = std::min(a[i], b[i]);
    box.hi[i] = std::max(a[i], b[i]);
  }
  std::vector<double> t;
  const TriangleOctree& tree = *octrees_[object];
  for (uint32_t id : tree.triangles_meeting_box(box)) {
    const Tri& tri = tree.mesh().triangles[id];
    const double s = segment_hit(a, b, tree.mesh().vertices[tri[0]], tree.mesh().vertices[tri[1]],
                                 tree.mesh().vertices[tri[2]]);
    if (s == s) t.push_back(s);
  }
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace hexref
