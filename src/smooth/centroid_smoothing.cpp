#include "smooth/centroid_smoothing.h"
#include "core/cancel.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <functional>

#include "exact/point_triangle_distance.h"
#include "octree/triangle_octree.h"
#include "quality/jacobian.h"

namespace hexref {

namespace {

enum class Role : uint8_t { Volume, Interface, Crease, Fixed, BoxFace, BoxEdge, Hanging };

struct Csr {
  std::vector<uint32_t> start, items;
  std::pair<const uint32_t*, const uint32_t*> of(size_t v) const {
    return {items.data() + start[v], items.data() + start[v + 1]};
  }
};

template <class Each>
Csr build_csr(size_t n, size_t m, Each each) {  // each(i, emit(v)) for i < m: item i belongs to vertices v
  Csr c;
  c.start.assign(n + 1, 0);
  for (size_t i = 0; i < m; ++i) each(i, [&](uint32_t v) { ++c.start[v + 1]; });
  for (size_t v = 0; v < n; ++v) c.start[v + 1] += c.start[v];
  c.items.resize(c.start.back());
  std::vector<uint32_t> fill(c.start.begin(), c.start.end() - 1);
  for (size_t i = 0; i < m; ++i) each(i, [&](uint32_t v) { c.items[fill[v]++] = static_cast<uint32_t>(i); });
  return c;
}

Vec3 centroid4(const std::vector<Vec3>& x, const std::array<uint32_t, 4>& q) {
  return 0.25 * ((x[q[0]] + x[q[1]]) + (x[q[2]] + x[q[3]]));
}

Vec3 hanging_position(const std::vector<Vec3>& x, const HangingNode& h) {
  if (h.kind == 2) return 0.5 * (x[h.masters[0]] + x[h.masters[1]]);
  return 0.25 * ((x[h.masters[0]] + x[h.masters[1]]) + (x[h.masters[2]] + x[h.masters[3]]));
}

class Smoother {
 public:
  Smoother(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
           const SurfaceIndex& surfaces, const SmoothOptions& options, SmoothStats& stats)
      : m_(mesh), domain_(domain), iface_(iface), tags_(tags), surfaces_(surfaces), options_(options), stats_(stats) {
    const size_t n = m_.vertices.size();
    v2h_ = build_csr(n, m_.hexes.size(), [&](size_t e, auto emit) {
      for (uint32_t v : m_.hexes[e]) emit(v);
    });
    classify();
  }

  void run() {
    stats_.steps_requested = options_.steps;
    const size_t n = m_.vertices.size();
    // Hanging nodes are re-set with this file's formula first, so that undoing their masters restores them
    // bit-exactly; they were within rounding of it already.
    const std::vector<Vec3> original = m_.vertices;
    std::vector<uint32_t> changed = reset_hanging();
    if (!hexes_valid(hexes_around(changed))) {
      m_.vertices = original;
      stats_.hanging_reset_inverted = true;
      return;
    }
    std::vector<Vec3> next(n);
    std::vector<char> moved(n);
    std::vector<double> before_quality;
    double floor = 0;
    for (int step = 0; step < options_.steps; ++step) {
      check_cancelled();
      const std::vector<Vec3> old = m_.vertices;
      tbb::parallel_for(size_t(0), n, [&](size_t v) { next[v] = new_position(old, v); });
      std::vector<uint32_t> moved_list;
      for (size_t v = 0; v < n; ++v) {
        moved[v] = !(next[v] == old[v]);
        if (moved[v]) moved_list.push_back(static_cast<uint32_t>(v)), m_.vertices[v] = next[v];
      }
      if (moved_list.empty()) break;
      ++stats_.steps_performed;
      std::vector<uint32_t> touched = moved_list;
      for (uint32_t h : reset_hanging()) touched.push_back(h);
      std::vector<uint32_t> check = hexes_around(touched);
      if (options_.min_quality > 0) {  // the scaled Jacobians before the step, for the optional quality gate
        // Later gate rounds check subsets of these hexes (those around undone vertices and their hanging nodes).
        before_quality.resize(m_.hexes.size());
        tbb::parallel_for(size_t(0), check.size(), [&](size_t i) {
          HexPoints x;
          for (int k = 0; k < 8; ++k) x[k] = old[m_.hexes[check[i]][k]];
          before_quality[check[i]] = scaled_jacobian(x);
        });
        // The floor never goes below the mesh's minimum before the step: the minimum cannot decrease.
        floor = std::max(options_.min_quality, global_min(old));
      }
      int64_t kept = static_cast<int64_t>(moved_list.size());
      for (;;) {
        std::vector<char> bad(check.size());
        tbb::parallel_for(size_t(0), check.size(), [&](size_t i) {
          const HexPoints x = hex_points(m_, check[i]);
          bad[i] = !corners_positive_exact(x);
          if (!bad[i] && options_.min_quality > 0) {
            const double q = scaled_jacobian(x);
            bad[i] = q < std::min(floor, before_quality[check[i]]);
          }
        });
        std::vector<uint32_t> undone;
        for (size_t i = 0; i < check.size(); ++i)
          if (bad[i])
            for (uint32_t u : m_.hexes[check[i]]) undo_roots(u, old, moved, undone);
        if (undone.empty()) break;
        ++stats_.gate_rounds;
        stats_.moves_undone += static_cast<int64_t>(undone.size());
        kept -= static_cast<int64_t>(undone.size());
        for (uint32_t h : reset_hanging()) undone.push_back(h);
        check = hexes_around(undone);
      }
      if (kept == 0) break;
    }
  }

 private:
  void classify() {
    const size_t n = m_.vertices.size();
    role_.assign(n, Role::Volume);
    axis_.assign(n, 0);
    hang_of_.assign(n, -1);
    for (size_t i = 0; i < m_.hanging.size(); ++i) hang_of_[m_.hanging[i].vertex] = static_cast<int32_t>(i);
    // Box quads: hex faces whose 4 vertices lie on one box plane (plane id 2*axis + side).
    auto plane_of = [&](uint32_t v, int axis) {
      const double c = m_.vertices[v][axis];
      return c == domain_.lo[axis] ? 0 : (c == domain_.hi[axis] ? 1 : -1);
    };
    for (size_t e = 0; e < m_.hexes.size(); ++e)
      for (int f = 0; f < 6; ++f) {
        std::array<uint32_t, 4> q;
        for (int i = 0; i < 4; ++i) q[i] = m_.hexes[e][kHexFaces[f][i]];
        for (int a = 0; a < 3; ++a) {
          const int s = plane_of(q[0], a);
          if (s >= 0 && plane_of(q[1], a) == s && plane_of(q[2], a) == s && plane_of(q[3], a) == s)
            box_quads_.push_back({q, 2 * a + s});
        }
      }
    v2b_ = build_csr(n, box_quads_.size(), [&](size_t i, auto emit) {
      for (uint32_t v : box_quads_[i].first) emit(v);
    });
    std::vector<char> used(n, 0);
    for (const Hex& h : m_.hexes)
      for (uint32_t v : h) used[v] = 1;
    for (size_t v = 0; v < n; ++v) {
      int on = 0, free_axis = 0, fixed_axis = 0;
      for (int a = 0; a < 3; ++a)
        if (plane_of(static_cast<uint32_t>(v), a) >= 0) ++on, fixed_axis = a;
        else free_axis = a;
      if (!used[v]) role_[v] = Role::Fixed;
      else if (hang_of_[v] >= 0) role_[v] = Role::Hanging, ++stats_.hanging_vertices;
      else if (on == 3) role_[v] = Role::Fixed, ++stats_.box_vertices;
      else if (on == 2) role_[v] = Role::BoxEdge, axis_[v] = static_cast<uint8_t>(free_axis), ++stats_.box_vertices;
      else if (on == 1) role_[v] = Role::BoxFace, axis_[v] = static_cast<uint8_t>(fixed_axis), ++stats_.box_vertices;
      else if (iface_.vertex_object[v] >= 0) {
        const FeatureTag t = tags_.empty() ? FeatureTag::Smooth : tags_[v];
        if (t == FeatureTag::Corner) role_[v] = Role::Fixed, ++stats_.fixed_feature_vertices;
        else if (t == FeatureTag::Edge && crease_neighbours(static_cast<uint32_t>(v)).size() == 2)
          role_[v] = Role::Crease, ++stats_.crease_vertices;
        else role_[v] = Role::Interface, ++stats_.interface_vertices;
      } else ++stats_.volume_vertices;
    }
    // Box-edge neighbours: hex-edge neighbours on the same box edge.
    edge_nbrs_.assign(n, {UINT32_MAX, UINT32_MAX});
    for (const Hex& h : m_.hexes)
      for (const auto& e : kHexEdges)
        for (int k = 0; k < 2; ++k) {
          const uint32_t a = h[e[k]], b = h[e[1 - k]];
          if (role_[a] != Role::BoxEdge) continue;
          bool same = true;
          for (int ax = 0; ax < 3; ++ax)
            if (ax != axis_[a] && m_.vertices[b][ax] != m_.vertices[a][ax]) same = false;
          if (!same) continue;
          auto& s = edge_nbrs_[a];
          if (s[0] == b || s[1] == b) continue;
          if (s[0] == UINT32_MAX) s[0] = b;
          else if (s[1] == UINT32_MAX) s[1] = b;
        }
    for (size_t v = 0; v < n; ++v)
      if (role_[v] == Role::BoxEdge && edge_nbrs_[v][1] == UINT32_MAX) role_[v] = Role::Fixed;
    // Hanging nodes in dependency order (masters first).
    std::vector<char> state(m_.hanging.size(), 0);
    std::function<void(size_t)> visit = [&](size_t i) {
      if (state[i]) return;
      state[i] = 1;
      const HangingNode& h = m_.hanging[i];
      for (int k = 0; k < h.kind; ++k)
        if (hang_of_[h.masters[k]] >= 0) visit(hang_of_[h.masters[k]]);
      hang_order_.push_back(static_cast<uint32_t>(i));
    };
    for (size_t i = 0; i < m_.hanging.size(); ++i) visit(i);
  }

  // Interface-edge neighbours of v that are tagged edge or corner (on v's object's interface).
  std::vector<uint32_t> crease_neighbours(uint32_t v) const {
    std::vector<uint32_t> out;
    if (tags_.empty()) return out;
    for (uint32_t i = iface_.vertex_quad_start[v]; i < iface_.vertex_quad_start[v + 1]; ++i) {
      const auto& q = iface_.quads[iface_.vertex_quads[i]].v;
      for (int k = 0; k < 4; ++k)
        if (q[k] == v)
          for (uint32_t u : {q[(k + 1) % 4], q[(k + 3) % 4]})
            if (tags_[u] != FeatureTag::Smooth && std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  Vec3 project(int object, const Vec3& p) const {
    if (!options_.project || object < 0) return p;
    const TriangleOctree& tree = surfaces_.octree(object);
    const NearestResult r = tree.nearest(p);
    if (r.triangle == UINT32_MAX) return p;
    const std::array<Vec3, 3> c = tree.canonical_corners(r.triangle);  // independent of triangle numbering
    return exact::closest_point(p, c[0], c[1], c[2]);
  }

  Vec3 new_position(const std::vector<Vec3>& x, size_t v) const {
    switch (role_[v]) {
      case Role::Fixed:
      case Role::Hanging:
        return x[v];
      case Role::Volume: {
        Vec3 s{0, 0, 0};
        auto [b, e] = v2h_.of(v);
        for (auto it = b; it != e; ++it) {
          const Hex& h = m_.hexes[*it];
          s += 0.125 * (((x[h[0]] + x[h[1]]) + (x[h[2]] + x[h[3]])) + ((x[h[4]] + x[h[5]]) + (x[h[6]] + x[h[7]])));
        }
        return (1.0 / static_cast<double>(e - b)) * s;
      }
      case Role::Interface: {
        Vec3 s{0, 0, 0};
        const uint32_t b = iface_.vertex_quad_start[v], e = iface_.vertex_quad_start[v + 1];
        for (uint32_t i = b; i < e; ++i) s += centroid4(x, iface_.quads[iface_.vertex_quads[i]].v);
        return project(iface_.vertex_object[v], (1.0 / (e - b)) * s);
      }
      case Role::Crease: {
        const auto nb = crease_neighbours(static_cast<uint32_t>(v));
        const Vec3 p = 0.5 * (0.5 * (x[v] + x[nb[0]]) + 0.5 * (x[v] + x[nb[1]]));
        return project(iface_.vertex_object[v], p);
      }
      case Role::BoxEdge: {
        const auto& nb = edge_nbrs_[v];
        Vec3 p = 0.5 * x[v] + 0.25 * (x[nb[0]] + x[nb[1]]);
        for (int a = 0; a < 3; ++a)
          if (a != axis_[v]) p[a] = x[v][a];  // exactly on the box edge
        return p;
      }
      case Role::BoxFace: {
        Vec3 s{0, 0, 0};
        int count = 0;
        const int plane = 2 * axis_[v] + (x[v][axis_[v]] == domain_.hi[axis_[v]]);
        auto [b, e] = v2b_.of(v);
        for (auto it = b; it != e; ++it)
          if (box_quads_[*it].second == plane) s += centroid4(x, box_quads_[*it].first), ++count;
        if (!count) return x[v];
        Vec3 p = (1.0 / count) * s;
        p[axis_[v]] = x[v][axis_[v]];  // exactly on the box plane
        return p;
      }
    }
    return x[v];
  }

  // Re-sets every hanging node to its constraint; returns those whose position changed.
  std::vector<uint32_t> reset_hanging() {
    std::vector<uint32_t> changed;
    for (uint32_t i : hang_order_) {
      const HangingNode& h = m_.hanging[i];
      const Vec3 p = hanging_position(m_.vertices, h);
      if (!(p == m_.vertices[h.vertex])) m_.vertices[h.vertex] = p, changed.push_back(h.vertex);
    }
    return changed;
  }

  // Undoes the moved vertices u depends on: u itself, or the masters of a hanging node, recursively.
  void undo_roots(uint32_t u, const std::vector<Vec3>& old, std::vector<char>& moved, std::vector<uint32_t>& undone) {
    if (hang_of_[u] >= 0) {
      const HangingNode& h = m_.hanging[hang_of_[u]];
      for (int k = 0; k < h.kind; ++k) undo_roots(h.masters[k], old, moved, undone);
      return;
    }
    if (!moved[u]) return;
    moved[u] = 0;
    m_.vertices[u] = old[u];
    undone.push_back(u);
  }

  std::vector<uint32_t> hexes_around(const std::vector<uint32_t>& verts) {
    mark_.resize(m_.hexes.size(), 0);
    std::vector<uint32_t> out;
    for (uint32_t v : verts) {
      auto [b, e] = v2h_.of(v);
      for (auto it = b; it != e; ++it)
        if (!mark_[*it]) mark_[*it] = 1, out.push_back(*it);
    }
    for (uint32_t h : out) mark_[h] = 0;
    std::sort(out.begin(), out.end());
    return out;
  }

  double global_min(const std::vector<Vec3>& x) const {
    std::vector<double> q(m_.hexes.size());
    tbb::parallel_for(size_t(0), m_.hexes.size(), [&](size_t e) {
      HexPoints p;
      for (int k = 0; k < 8; ++k) p[k] = x[m_.hexes[e][k]];
      q[e] = scaled_jacobian(p);
    });
    return q.empty() ? 1.0 : *std::min_element(q.begin(), q.end());
  }

  bool hexes_valid(const std::vector<uint32_t>& hexes) const {
    for (uint32_t e : hexes)
      if (!corners_positive_exact(hex_points(m_, e))) return false;
    return true;
  }

  HexMesh& m_;
  const Box3& domain_;
  const InterfaceSet& iface_;
  const std::vector<FeatureTag>& tags_;
  const SurfaceIndex& surfaces_;
  const SmoothOptions& options_;
  SmoothStats& stats_;
  Csr v2h_, v2b_;
  std::vector<std::pair<std::array<uint32_t, 4>, int>> box_quads_;
  std::vector<Role> role_;
  std::vector<uint8_t> axis_;
  std::vector<int32_t> hang_of_;
  std::vector<uint32_t> hang_order_;
  std::vector<std::array<uint32_t, 2>> edge_nbrs_;
  std::vector<char> mark_;
};

}  // namespace

void smooth_mesh(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
                 const SurfaceIndex& surfaces, const SmoothOptions& options, SmoothStats& stats) {
  const JacobianSummary before = summarize_jacobians(mesh);
  stats.min_scaled_jacobian_before = before.min_scaled_jacobian;
  stats.mean_scaled_jacobian_before = before.mean_scaled_jacobian;
  if (options.steps > 0) Smoother(mesh, domain, iface, tags, surfaces, options, stats).run();
  else stats.steps_requested = 0;
  const JacobianSummary after = summarize_jacobians(mesh);
  stats.min_scaled_jacobian_after = after.min_scaled_jacobian;
  stats.mean_scaled_jacobian_after = after.mean_scaled_jacobian;
}

}  // namespace hexref
