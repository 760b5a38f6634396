// TriangleOctree: a pointer-free octree of triangles over the meshing domain (S23-S26, S34).
//
// Build: every triangle is pushed top-down into each child box it meets (exact closed triangle/box test,
// exact/triangle_box.h); a node becomes a leaf at depth max_depth or when it holds <= leaf_size triangles.
// Children split their parent at the double midpoint, so siblings tile the parent exactly. Triangles not
// contained in the domain box are kept in an "overflow" list that every query scans, so queries are
// correct for any point and any box, not only inside the domain. Cost: O(D n) exact box tests.
//
// Queries are const, allocate only locals, and are safe for concurrent readers. Arithmetic per query:
//   triangles_meeting_box, any_triangle_meets_box: exact (closed box vs closed triangle).
//   nearest: floating point (best-first over box lower bounds; ties broken by the smaller id).
//   compare_distance_to_surface: exact sign of min_t dist^2(p,t) - w^2; floating pruning is made safe by a
//     margin 2^-26 * scale (scale = largest coordinate magnitude of the domain, the mesh and p), far above the
//     rounding of the floating closest-point routine; survivors are decided exactly.
//   side: exact parity of the +x ray from p + (eps^3, eps, eps^2) (exact/ray_crossing.h).
#pragma once
#include <cstddef>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/sign.h"
#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

struct NearestResult {
  uint32_t triangle = std::numeric_limits<uint32_t>::max();  // max() when the mesh is empty
  double squared_distance = std::numeric_limits<double>::infinity();
};

struct OctreeStats {
  size_t nodes = 0;
  size_t leaves = 0;
  int depth = 0;               // deepest leaf
  size_t stored_ids = 0;       // sum over leaves of their list sizes
  size_t max_leaf_size = 0;
  size_t overflow_triangles = 0;
  size_t bytes = 0;            // heap memory held by the octree (excluding the mesh)
};

class TriangleOctree {
 public:
  static constexpr int kMaxDepthLimit = 30;

  // domain: the closed box the octree subdivides. max_depth in [0, kMaxDepthLimit] (else Error BadOption).
  TriangleOctree(SurfaceMesh mesh, const Box3& domain, int max_depth, size_t leaf_size = 8);

  const SurfaceMesh& mesh() const { return mesh_; }
  const Box3& domain() const { return nodes_.front().box; }
  int max_depth() const { return max_depth_; }
  size_t leaf_size() const { return leaf_size_; }
  size_t leaf_count() const { return stats_.leaves; }
  const OctreeStats& stats() const { return stats_; }

  // Every triangle whose closed set meets the closed box, sorted ascending. Exact.
  std::vector<uint32_t> triangles_meeting_box(const Box3& box) const;
  bool any_triangle_meets_box(const Box3& box) const;

  // Closest triangle and its squared distance. Floating point, computed on each triangle's canonical corners
  // and with ties broken by the canonical order, so the answer does not depend on triangle numbering.
  // `hint` (any triangle id, e.g. the answer for a nearby point) is considered first: it only tightens the
  // pruning bound early, the answer is the same with or without it.
  NearestResult nearest(const Vec3& p, uint32_t hint = std::numeric_limits<uint32_t>::max()) const;

  // A triangle's corners rotated to start at the lexicographically smallest (orientation kept): floating-point
  // constructions on them give the same bits whatever the triangle's id or starting corner.
  std::array<Vec3, 3> canonical_corners(uint32_t t) const;
  // A total order on triangles by their canonical corners (ids only for identical geometry).
  bool canonical_less(uint32_t a, uint32_t b) const;

  // Sign of (min over triangles of dist^2(p, t)) - w^2. Exact. Positive for an empty mesh.
  Sign compare_distance_to_surface(const Vec3& p, double w) const;

  // Negative inside, Positive outside a closed surface (parity; orientation is not used). Never Zero:
  // a point on the surface gets the side of its perturbation p + (eps^3, eps, eps^2). Exact.
  Sign side(const Vec3& p) const;

 private:
  struct Node {
    Box3 box;
    int32_t first_child = -1;  // 8 consecutive nodes, child index bits: x = 1, y = 2, z = 4; -1 for a leaf
    uint32_t begin = 0;        // leaf: range [begin, begin + count) of ids_
    uint32_t count = 0;
  };

  void build(uint32_t node, std::vector<uint32_t>& tris, int depth);
  const Vec3& corner(uint32_t t, int k) const { return mesh_.vertices[mesh_.triangles[t][k]]; }
  bool meets(uint32_t t, const Box3& box) const;
  double scale_for(const Vec3& p) const;
  // Appends the ids stored in the leaves whose box passes `keep`, filtered by `keep` on each triangle's bounding
  // box (duplicates possible: a triangle is stored in every leaf it meets).
  template <class Keep>
  void collect_from_leaves(const Keep& keep, std::vector<uint32_t>& out) const {
    std::array<uint32_t, 8 * kMaxDepthLimit + 8> stack;  // depth-first: at most 7 siblings pending per level
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!keep(node.box)) continue;
      if (node.first_child >= 0) {
        for (int c = 0; c < 8; ++c) stack[top++] = static_cast<uint32_t>(node.first_child + c);
        continue;
      }
      for (uint32_t i = node.begin; i < node.begin + node.count; ++i)
        if (keep(tri_bbox_[ids_[i]])) out.push_back(ids_[i]);
    }
  }

  SurfaceMesh mesh_;
  std::vector<Box3> tri_bbox_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> ids_;
  std::vector<uint32_t> overflow_;
  int max_depth_ = 0;
  size_t leaf_size_ = 8;
  double scale_ = 0;  // largest |coordinate| of the domain and the mesh
  OctreeStats stats_;
};

}  // namespace hexref
