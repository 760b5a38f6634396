// SurfaceIndex: the queries the subdivision stages ask of the input surfaces (paper S23-S26, S34), one
// triangle octree per object.
//
// Arithmetic: region_of, objects_meeting_box and classify are exact (ray parity with symbolic perturbation,
// exact triangle-box overlap, exact squared distance against the squared band); distance and crossing
// positions are floating point (constructions, never decisions).
#pragma once
#include <memory>
#include <vector>

#include "core/sign.h"
#include "core/surface.h"

namespace hexref {

class TriangleOctree;

enum class VertexClass : int8_t { In = -1, Boundary = 0, Out = 1 };

class SurfaceIndex {
 public:
  // nesting_depth[k]: how many other objects contain object k; parent[k]: the region just outside object k
  // (0 = exterior, j+1 = object j). Object k is region k+1.
  SurfaceIndex(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth, const Box3& domain,
               int max_depth);
  ~SurfaceIndex();
  SurfaceIndex(const SurfaceIndex&) = delete;
  SurfaceIndex& operator=(const SurfaceIndex&) = delete;

  int objects() const { return static_cast<int>(octrees_.size()); }
  int parent_region(int region) const { return region == 0 ? -1 : parent_[region - 1]; }
  // The innermost object containing p, as a region id (0 = exterior). Exact.
  int region_of(const Vec3& p) const;
  // Objects (0-based) whose closed surface meets the closed box. Exact.
  void objects_meeting_box(const Box3& box, std::vector<int>& out) const;
  bool any_meets_box(const Box3& box) const;
  // S34: Boundary when the distance to the nearest surface is <= w (inclusive), else In/Out by region != 0
  // relative to the given region's object. Exact.
  Sign compare_distance(const Vec3& p, double w) const;
  double distance(const Vec3& p) const;  // floating point: to the nearest triangle of any object
  double distance_to_object(int object, const Vec3& p) const;
  // Parameters t in [0,1] where the segment a + t (b - a) meets object's triangles (floating point, the same
  // bits for any order of a triangle's corners), sorted.
  std::vector<double> crossings(int object, const Vec3& a, const Vec3& b) const;
  const TriangleOctree& octree(int object) const { return *octrees_[object]; }

 private:
  std::vector<std::unique_ptr<TriangleOctree>> octrees_;
  std::vector<Box3> bounds_;
  std::vector<int> depth_;
  std::vector<int> parent_;
};

}  // namespace hexref
