#include "octree/triangle_octree.h"

#include <algorithm>
#include <functional>
#include <array>
#include <cmath>
#include <queue>
#include <string>
#include <utility>

#include "core/error.h"
#include "exact/point_triangle_distance.h"
#include "exact/ray_crossing.h"
#include "exact/triangle_box.h"

namespace hexref {
namespace {

// DFS stacks: popping one node pushes at most 8, so depth D needs at most 7 D + 1 slots.
using NodeStack = std::array<uint32_t, 8 * TriangleOctree::kMaxDepthLimit + 8>;

bool boxes_meet(const Box3& a, const Box3& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}

bool box_contains(const Box3& outer, const Box3& inner) {
  for (int k = 0; k < 3; ++k)
    if (!(outer.lo[k] <= inner.lo[k] && inner.hi[k] <= outer.hi[k])) return false;
  return true;
}

double box_squared_distance(const Vec3& p, const Box3& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({b.lo[k] - p[k], 0.0, p[k] - b.hi[k]});
    s += g * g;
  }
  return s;
}

// The closed box may meet the +x ray from the perturbed p (see side()).
bool may_meet_ray(const Box3& b, const Vec3& p) {
  return b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z && p.z <= b.hi.z && b.hi.x >= p.x;
}

double max_abs(const Vec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

void sort_unique(std::vector<uint32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

TriangleOctree::TriangleOctree(SurfaceMesh mesh, const Box3& domain, int max_depth, size_t leaf_size)
    : mesh_(std::move(mesh)), max_depth_(max_depth), leaf_size_(leaf_size) {
  if (max_depth < 0 || max_depth > kMaxDepthLimit)
    throw Error(ErrorKind::BadOption, "octree depth " + std::to_string(max_depth) + " outside [0, " +
                                          std::to_string(kMaxDepthLimit) + "]");
  for (int k = 0; k < 3; ++k)
    if (!(domain.lo[k] <= domain.hi[k])) throw Error(ErrorKind::BadOption, "octree domain box is empty");
  scale_ = std::max(max_abs(domain.lo), max_abs(domain.hi));
  const size_t n = mesh_.triangles.size();
  tri_bbox_.resize(n);
  std::vector<uint32_t> inside;
  inside.reserve(n);
  for (uint32_t t = 0; t < n; ++t) {
    Box3 b{corner(t, 0), corner(t, 0)};
    for (int i = 1; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], corner(t, i)[k]);
        b.hi[k] = std::max(b.hi[k], corner(t, i)[k]);
      }
    tri_bbox_[t] = b;
    scale_ = std::max({scale_, max_abs(b.lo), max_abs(b.hi)});
    (box_contains(domain, b) ? inside : overflow_).push_back(t);
  }
  nodes_.push_back(Node{domain});
  build(0, inside, 0);

  stats_.nodes = nodes_.size();
  stats_.stored_ids = ids_.size();
  stats_.overflow_triangles = overflow_.size();
  for (const Node& node : nodes_)
    if (node.first_child < 0) {
      ++stats_.leaves;
      stats_.max_leaf_size = std::max<size_t>(stats_.max_leaf_size, node.count);
    }
  stats_.bytes = nodes_.capacity() * sizeof(Node) + ids_.capacity() * sizeof(uint32_t) +
                 tri_bbox_.capacity() * sizeof(Box3) + overflow_.capacity() * sizeof(uint32_t);
}

bool TriangleOctree::meets(uint32_t t, const Box3& box) const {
  // A triangle lies in its bounding box: when that box is inside the closed box they meet (exact
  // comparisons), which settles most build tests without the separating-axis predicate.
  return boxes_meet(tri_bbox_[t], box) &&
         (box_contains(box, tri_bbox_[t]) || exact::triangle_meets_box(corner(t, 0), corner(t, 1), corner(t, 2), box));
}

double TriangleOctree::scale_for(const Vec3& p) const { return std::max(scale_, max_abs(p)); }

void TriangleOctree::build(uint32_t node, std::vector<uint32_t>& tris, int depth) {
  stats_.depth = std::max(stats_.depth, depth);
  const Box3 box = nodes_[node].box;
  Vec3 mid = 0.5 * (box.lo + box.hi);
  bool splittable = depth < max_depth_ && tris.size() > leaf_size_;
  for (int k = 0; k < 3; ++k) splittable = splittable && box.lo[k] < mid[k] && mid[k] < box.hi[k];
  if (!splittable) {
    nodes_[node].begin = static_cast<uint32_t>(ids_.size());
    nodes_[node].count = static_cast<uint32_t>(tris.size());
    ids_.insert(ids_.end(), tris.begin(), tris.end());
    return;
  }
  const uint32_t first = static_cast<uint32_t>(nodes_.size());
  nodes_[node].first_child = static_cast<int32_t>(first);
  for (int c = 0; c < 8; ++c) {
    Box3 child = box;
    for (int k = 0; k < 3; ++k) ((c >> k) & 1 ? child.lo[k] : child.hi[k]) = mid[k];
    nodes_.push_back(Node{child});
  }
  for (int c = 0; c < 8; ++c) {
    std::vector<uint32_t> sub;
    const Box3 child = nodes_[first + c].box;
    for (uint32_t t : tris)
      if (meets(t, child)) sub.push_back(t);
    build(first + c, sub, depth + 1);
  }
  std::vector<uint32_t>().swap(tris);  // the parent's list is no longer needed
}

std::vector<uint32_t> TriangleOctree::triangles_meeting_box(const Box3& box) const {
  std::vector<uint32_t> out;
  for (int k = 0; k < 3; ++k)
    if (box.lo[k] > box.hi[k]) return out;
  collect_from_leaves([&](const Box3& b) { return boxes_meet(b, box); }, out);
  sort_unique(out);
  std::erase_if(out, [&](uint32_t t) { return !exact::triangle_meets_box(corner(t, 0), corner(t, 1), corner(t, 2), box); });
  for (uint32_t t : overflow_)
    if (meets(t, box)) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

bool TriangleOctree::any_triangle_meets_box(const Box3& box) const {
  for (int k = 0; k < 3; ++k)
    if (box.lo[k] > box.hi[k]) return false;
  for (uint32_t t : overflow_)
    if (meets(t, box)) return true;
  NodeStack stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!boxes_meet(node.box, box)) continue;
    if (node.first_child >= 0) {
      for (int c = 0; c < 8; ++c) stack[top++] = static_cast<uint32_t>(node.first_child + c);
      continue;
    }
    for (uint32_t i = node.begin; i < node.begin + node.count; ++i)
      if (meets(ids_[i], box)) return true;
  }
  return false;
}

std::array<Vec3, 3> TriangleOctree::canonical_corners(uint32_t t) const {
  int first = 0;
  for (int k = 1; k < 3; ++k)
    if (lex_less(corner(t, k), corner(t, first))) first = k;
  return {corner(t, first), corner(t, (first + 1) % 3), corner(t, (first + 2) % 3)};
}

bool TriangleOctree::canonical_less(uint32_t a, uint32_t b) const {
  const std::array<Vec3, 3> x = canonical_corners(a), y = canonical_corners(b);
  for (int k = 0; k < 3; ++k) {
    if (lex_less(x[k], y[k])) return true;
    if (lex_less(y[k], x[k])) return false;
  }
  return a < b;
}

NearestResult TriangleOctree::nearest(const Vec3& p, uint32_t hint) const {
  NearestResult best;
  auto consider = [&](uint32_t t) {
    const std::array<Vec3, 3> c = canonical_corners(t);
    const double d2 = exact::squared_distance(p, c[0], c[1], c[2]);
    if (d2 < best.squared_distance ||
        (d2 == best.squared_distance && (best.triangle == UINT32_MAX || canonical_less(t, best.triangle))))
      best = {t, d2};
  };
  if (hint < mesh_.triangles.size()) consider(hint);
  for (uint32_t t : overflow_) consider(t);
  // A node is skipped only when its lower bound is clearly above the best, so that equal distances found
  // through other leaves still compete on id (the result does not depend on visiting order, nor on the hint:
  // every triangle within the final best's bound is considered either way).
  auto prunable = [&](double bound) { return bound > best.squared_distance * (1 + 0x1p-30); };
  using Entry = std::pair<double, uint32_t>;
  // A min-heap on a per-thread buffer (no allocation per query); entries are unique, so the pop order is
  // fixed by their values alone.
  thread_local std::vector<Entry> heap;
  heap.clear();
  const auto later = std::greater<Entry>();
  heap.push_back({box_squared_distance(p, nodes_[0].box), 0});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [bound, index] = heap.back();
    heap.pop_back();
    if (prunable(bound)) break;
    const Node& node = nodes_[index];
    if (node.first_child >= 0) {
      for (int c = 0; c < 8; ++c) {
        const uint32_t child = static_cast<uint32_t>(node.first_child + c);
        const double b = box_squared_distance(p, nodes_[child].box);
        if (!prunable(b)) heap.push_back({b, child}), std::push_heap(heap.begin(), heap.end(), later);
      }
      continue;
    }
    for (uint32_t i = node.begin; i < node.begin + node.count; ++i)
      if (!prunable(box_squared_distance(p, tri_bbox_[ids_[i]]))) consider(ids_[i]);
  }
  return best;
}

Sign TriangleOctree::compare_distance_to_surface(const Vec3& p, double w) const {
  w = std::fabs(w);
  const double margin = 0x1p-26 * scale_for(p);
  const double outer = (w + margin) * (w + margin);
  const double inner = w > margin ? (w - margin) * (w - margin) : -1.0;
  std::vector<uint32_t> pending;  // within the margin of the band edge: decided exactly after dedupe
  auto exact_sign = [&](uint32_t t) {
    return exact::compare_squared_distance(p, corner(t, 0), corner(t, 1), corner(t, 2), w);
  };
  // Returns true when t proves the answer Negative.
  auto consider = [&](uint32_t t) {
    if (box_squared_distance(p, tri_bbox_[t]) > outer) return false;
    const double d2 = exact::squared_distance(p, corner(t, 0), corner(t, 1), corner(t, 2));
    if (d2 > outer) return false;
    if (d2 < inner && exact_sign(t) == Sign::Negative) return true;
    pending.push_back(t);
    return false;
  };
  for (uint32_t t : overflow_)
    if (consider(t)) return Sign::Negative;
  NodeStack stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_squared_distance(p, node.box) > outer) continue;
    if (node.first_child >= 0) {
      for (int c = 0; c < 8; ++c) stack[top++] = static_cast<uint32_t>(node.first_child + c);
      continue;
    }
    for (uint32_t i = node.begin; i < node.begin + node.count; ++i)
      if (consider(ids_[i])) return Sign::Negative;
  }
  sort_unique(pending);
  Sign result = Sign::Positive;
  for (uint32_t t : pending) {
    const Sign s = exact_sign(t);
    if (s == Sign::Negative) return s;
    if (s == Sign::Zero) result = Sign::Zero;
  }
  return result;
}

Sign TriangleOctree::side(const Vec3& p) const {
  // Conservative candidates: a triangle crossed by the perturbed ray meets it at a point of some closed leaf
  // that stores it; that leaf's (y,z) range contains (p_y, p_z) and its x range reaches p_x (limit eps -> 0).
  std::vector<uint32_t> candidates;
  for (uint32_t t : overflow_)
    if (may_meet_ray(tri_bbox_[t], p)) candidates.push_back(t);
  collect_from_leaves([&](const Box3& b) { return may_meet_ray(b, p); }, candidates);
  sort_unique(candidates);
  bool inside = false;
  for (uint32_t t : candidates)
    if (exact::perturbed_ray_crosses_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2))) inside = !inside;
  return inside ? Sign::Negative : Sign::Positive;
}

}  // namespace hexref
