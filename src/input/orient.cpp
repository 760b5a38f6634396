#include "input/orient.h"

#include <algorithm>
#include <array>
#include <deque>
#include <numeric>
#include <string>
#include <utility>

#include "core/error.h"
#include "exact/ray_parity.h"
#include "exact/signed_volume.h"
#include "input/edge_table.h"

namespace hexref {
namespace {

std::string where(const SurfaceObject& o) { return o.file + ", component " + std::to_string(o.component); }

// Across each of a triangle's three edges (by slot): the neighbouring triangle, the neighbour's slot for
// the same edge, and whether the triangle runs that edge lo -> hi.
struct Adjacency {
  std::vector<std::array<uint32_t, 3>> neighbour;
  std::vector<std::array<uint8_t, 3>> neighbour_slot;
  std::vector<std::array<bool, 3>> forward;
};

Adjacency closed_manifold_adjacency(const SurfaceObject& object) {
  for (const Tri& t : object.mesh.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      throw Error(ErrorKind::InvariantViolated, where(object) + ": orientation needs distinct triangle corners",
                  object.file);
  const EdgeTable edges = build_edge_table(object.mesh);
  Adjacency adj;
  adj.neighbour.resize(object.mesh.triangles.size());
  adj.neighbour_slot.resize(object.mesh.triangles.size());
  adj.forward.resize(object.mesh.triangles.size());
  for (size_t g = 0; g < edges.edge_count(); ++g) {
    if (edges.uses_of(g) != 2)
      throw Error(ErrorKind::InvariantViolated,
                  where(object) + ": orientation needs every edge used by exactly two triangles", object.file);
    const EdgeUse& p = edges.use(g, 0);
    const EdgeUse& q = edges.use(g, 1);
    adj.neighbour[p.triangle][p.slot] = q.triangle;
    adj.neighbour[q.triangle][q.slot] = p.triangle;
    adj.neighbour_slot[p.triangle][p.slot] = q.slot;
    adj.neighbour_slot[q.triangle][q.slot] = p.slot;
    adj.forward[p.triangle][p.slot] = p.forward;
    adj.forward[q.triangle][q.slot] = q.forward;
  }
  return adj;
}

[[noreturn]] void throw_conflict(const SurfaceObject& o, uint32_t t, uint8_t slot, uint32_t u) {
  const Tri& tri = o.mesh.triangles[t];
  const int64_t a = o.source_vertex.empty() ? tri[slot] : o.source_vertex[tri[slot]];
  const int64_t b = o.source_vertex.empty() ? tri[(slot + 1) % 3] : o.source_vertex[tri[(slot + 1) % 3]];
  const int64_t ft = o.source_triangle.empty() ? t : o.source_triangle[t];
  const int64_t fu = o.source_triangle.empty() ? u : o.source_triangle[u];
  throw Error(ErrorKind::NonOrientable,
              where(o) + ": surface is not orientable: triangles " + std::to_string(ft) + " and " +
                  std::to_string(fu) + " cannot agree on the direction of edge (" + std::to_string(a) + ", " +
                  std::to_string(b) + ")",
              o.file, {ft, fu});
}

}  // namespace

void flip_triangle(Tri& t) { std::swap(t[1], t[2]); }

std::vector<uint8_t> consistency_flips(const SurfaceObject& object) {
  const Adjacency adj = closed_manifold_adjacency(object);
  const size_t n = object.mesh.triangles.size();
  constexpr uint8_t kUnset = 2;
  std::vector<uint8_t> flip(n, kUnset);
  std::deque<uint32_t> queue;
  for (uint32_t seed = 0; seed < n; ++seed) {
    if (flip[seed] != kUnset) continue;
    flip[seed] = 0;
    queue.push_back(seed);
    while (!queue.empty()) {
      const uint32_t t = queue.front();
      queue.pop_front();
      for (uint8_t k = 0; k < 3; ++k) {
        const uint32_t u = adj.neighbour[t][k];
        const uint8_t m = adj.neighbour_slot[t][k];
        // After flipping, t and u must run the shared edge in opposite directions.
        const uint8_t need = (adj.forward[u][m] ^ adj.forward[t][k] ^ flip[t] ^ 1) & 1;
        if (flip[u] == kUnset) {
          flip[u] = need;
          queue.push_back(u);
        } else if (flip[u] != need) {
          throw_conflict(object, t, k, u);
        }
      }
    }
  }
  return flip;
}

int64_t make_consistent(SurfaceObject& object) {
  const std::vector<uint8_t> flip = consistency_flips(object);
  int64_t flipped = 0;
  for (size_t t = 0; t < flip.size(); ++t)
    if (flip[t]) {
      flip_triangle(object.mesh.triangles[t]);
      ++flipped;
    }
  return flipped;
}

std::vector<int> nesting_depths(const std::vector<SurfaceObject>& objects) {
  std::vector<int> depth(objects.size(), 0);
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].mesh.vertices.empty()) continue;
    const Vec3 p = objects[i].mesh.vertices[0];
    for (size_t j = 0; j < objects.size(); ++j)
      if (j != i && exact::side_of_closed_surface(objects[j].mesh, p) == Sign::Negative) ++depth[i];
  }
  return depth;
}

std::vector<OrientationReport> orient_objects(std::vector<SurfaceObject>& objects) {
  std::vector<OrientationReport> reports(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) reports[i].triangles_flipped_for_consistency = make_consistent(objects[i]);
  const std::vector<int> depth = nesting_depths(objects);
  for (size_t i = 0; i < objects.size(); ++i) {
    SurfaceObject& o = objects[i];
    reports[i].nesting_depth = depth[i];
    mpq_class volume = exact_signed_volume(o.mesh);
    if (sgn(volume) == 0)
      throw Error(ErrorKind::InvariantViolated, where(o) + ": closed surface has exactly zero signed volume", o.file);
    if (sgn(volume) < 0) {
      for (Tri& t : o.mesh.triangles) flip_triangle(t);
      volume = -volume;
      reports[i].flipped_globally = true;
    }
    reports[i].signed_volume = volume.get_d();
  }
  return reports;
}

namespace {

void rotate_smallest_first(const std::vector<Vec3>& vertices, Tri& t) {
  int first = 0;
  for (int k = 1; k < 3; ++k)
    if (lex_less(vertices[t[k]], vertices[t[first]])) first = k;
  std::rotate(t.begin(), t.begin() + first, t.end());
}

bool corners_less(const std::vector<Vec3>& vertices, const Tri& a, const Tri& b) {
  for (int k = 0; k < 3; ++k) {
    if (lex_less(vertices[a[k]], vertices[b[k]])) return true;
    if (lex_less(vertices[b[k]], vertices[a[k]])) return false;
  }
  return false;
}

}  // namespace

void canonicalise(SurfaceObject& o) {
  SurfaceMesh& m = o.mesh;
  for (Tri& t : m.triangles) rotate_smallest_first(m.vertices, t);
  std::vector<uint32_t> order(m.triangles.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return corners_less(m.vertices, m.triangles[a], m.triangles[b]); });
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> renumber(m.vertices.size(), kNone);
  SurfaceMesh out;
  std::vector<int64_t> source_triangle, source_vertex;
  for (uint32_t t : order) {
    Tri tri = m.triangles[t];
    for (uint32_t& v : tri) {
      if (renumber[v] == kNone) {
        renumber[v] = static_cast<uint32_t>(out.vertices.size());
        out.vertices.push_back(m.vertices[v]);
        if (!o.source_vertex.empty()) source_vertex.push_back(o.source_vertex[v]);
      }
      v = renumber[v];
    }
    out.triangles.push_back(tri);
    if (!o.source_triangle.empty()) source_triangle.push_back(o.source_triangle[t]);
  }
  for (uint32_t v = 0; v < m.vertices.size(); ++v)  // unused vertices (none in a component) stay, last
    if (renumber[v] == kNone) {
      out.vertices.push_back(m.vertices[v]);
      if (!o.source_vertex.empty()) source_vertex.push_back(o.source_vertex[v]);
    }
  m = std::move(out);
  o.source_triangle = std::move(source_triangle);
  o.source_vertex = std::move(source_vertex);
}

}  // namespace hexref
