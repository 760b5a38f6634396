#include "decimate/boundary_merge.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/cancel.h"
#include "invariants/face_table.h"
#include "quality/hex_volume.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/csr.h"
#include "smooth/pinned_vertices.h"

namespace hexref {

namespace {

// hex * 6 + face -> the hex across that face; -1 when the face is not shared by exactly two hexes.
std::vector<int64_t> face_neighbours(const HexMesh& mesh) {
  std::vector<int64_t> across(mesh.hexes.size() * 6, -1);
  const FaceTable faces(mesh);
  faces.for_each_group([&](const FaceTable::Group& g) {
    if (g.size() != 2) return;
    const FaceTable::Entry& a = faces.entries()[g.begin];
    const FaceTable::Entry& b = faces.entries()[g.begin + 1];
    across[a.slot] = static_cast<int64_t>(b.hex());
    across[b.slot] = static_cast<int64_t>(a.hex());
  });
  return across;
}

// The one face of each hex against another region; -1 when it has none, several, or a face without a neighbour.
std::vector<int> single_boundary_face(const HexMesh& mesh, const std::vector<int64_t>& across) {
  std::vector<int> face(mesh.hexes.size(), -1);
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    int found = -1, count = 0;
    bool closed = true;
    for (int f = 0; f < 6; ++f) {
      const int64_t n = across[e * 6 + f];
      if (n < 0) closed = false;
      else if (mesh.region[n] != mesh.region[e]) found = f, ++count;
    }
    if (closed && count == 1) face[e] = found;
  }
  return face;
}

std::array<uint32_t, 4> face_ids(const Hex& h, int f) {
  return {h[kHexFaces[f][0]], h[kHexFaces[f][1]], h[kHexFaces[f][2]], h[kHexFaces[f][3]]};
}
bool contains(const std::array<uint32_t, 4>& ids, uint32_t v) { return std::find(ids.begin(), ids.end(), v) != ids.end(); }

// The two vertices faces f and g of h share, sorted; false when they share none (opposite or equal faces).
bool shared_edge(const Hex& h, int f, int g, std::array<uint32_t, 2>& edge) {
  if (f == g) return false;
  const auto a = face_ids(h, f), b = face_ids(h, g);
  int n = 0;
  for (uint32_t v : a)
    if (contains(b, v)) {
      if (n == 2) return false;
      edge[n++] = v;
    }
  if (n != 2) return false;
  if (edge[0] > edge[1]) std::swap(edge[0], edge[1]);
  return true;
}

Vec3 face_normal(const HexMesh& mesh, const Hex& h, int f) {  // cross product of the diagonals, outward
  const auto c = face_ids(h, f);
  return cross(mesh.vertices[c[2]] - mesh.vertices[c[0]], mesh.vertices[c[3]] - mesh.vertices[c[1]]);
}

HexPoints points_of(const HexMesh& mesh, const Hex& h) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x[i] = mesh.vertices[h[i]];
  return x;
}

// The vertex joined to corner `local` of h by the hex edge that leaves face `f`'s vertex set.
uint32_t across_edge(const Hex& h, int local, const std::array<uint32_t, 4>& f) {
  for (int n : kCornerNeighbours[local])
    if (!contains(f, h[n])) return h[n];
  return h[local];  // unreachable for a valid hex (each face corner has one edge leaving the face)
}

int local_index(const Hex& h, uint32_t v) {
  for (int i = 0; i < 8; ++i)
    if (h[i] == v) return i;
  return -1;
}

struct Candidate {
  double angle;  // degrees
  uint32_t a, b;
  int face_a;    // the shared face F as a face of a
};

std::vector<Candidate> find_candidates(const HexMesh& mesh, const std::vector<int64_t>& across,
                                       const std::vector<int>& boundary_face, const std::vector<char>& pinned,
                                       const Csr& around, double max_angle) {
  auto eligible = [&](size_t e) {
    if (boundary_face[e] < 0) return false;
    for (uint32_t v : mesh.hexes[e])
      if (pinned[v]) return false;
    return true;
  };
  std::vector<Candidate> out;
  for (size_t a = 0; a < mesh.hexes.size(); ++a) {
    if (!eligible(a)) continue;
    const Hex& ha = mesh.hexes[a];
    const int qa = boundary_face[a];
    for (int f = 0; f < 6; ++f) {
      std::array<uint32_t, 2> edge_a, edge_b;
      if (!shared_edge(ha, f, qa, edge_a)) continue;  // F must meet q_A in an edge
      const int64_t b = across[a * 6 + f];
      if (b <= static_cast<int64_t>(a) || !eligible(b) || mesh.region[b] != mesh.region[a]) continue;
      if (!mesh.level.empty() && mesh.level[b] != mesh.level[a]) continue;
      const Hex& hb = mesh.hexes[b];
      const auto fa = face_ids(ha, f);
      int g = -1;
      for (int k = 0; k < 6 && g < 0; ++k) {
        auto x = face_ids(hb, k), y = fa;
        std::sort(x.begin(), x.end());
        std::sort(y.begin(), y.end());
        if (x == y) g = k;
      }
      if (g < 0 || !shared_edge(hb, g, boundary_face[b], edge_b) || edge_b != edge_a) continue;
      // Every node of F must stay used by a hex other than a and b.
      bool used_elsewhere = true;
      for (uint32_t v : fa) {
        const auto [lo, hi] = around.of(v);
        used_elsewhere = used_elsewhere && std::any_of(lo, hi, [&](uint32_t e) { return e != a && e != b; });
      }
      if (!used_elsewhere) continue;
      const Vec3 na = face_normal(mesh, ha, qa), nb = face_normal(mesh, hb, boundary_face[b]);
      const double la = norm(na), lb = norm(nb);
      if (!(la > 0 && lb > 0)) continue;
      const double angle = std::acos(std::clamp(dot(na, nb) / (la * lb), -1.0, 1.0)) * 180 / M_PI;
      if (angle <= max_angle) out.push_back({angle, static_cast<uint32_t>(a), static_cast<uint32_t>(b), f});
    }
  }
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.angle, x.a, x.b) < std::tie(y.angle, y.a, y.b);
  });
  return out;
}

}  // namespace

void merge_boundary_cells(HexMesh& mesh, const Box3& domain, const SurfaceIndex& surfaces, double tolerance,
                          const std::vector<FeatureTag>& tags, const BoundaryMergeOptions& options,
                          BoundaryMergeStats& stats) {
  stats = {};
  if (options.max_angle_degrees < 0 || mesh.region.size() != mesh.hexes.size()) return;
  stats.enabled = true;
  stats.min_scaled_jacobian_before = stats.min_scaled_jacobian_after = minimum_scaled_jacobian(mesh);
  const std::vector<int64_t> across = face_neighbours(mesh);
  const std::vector<int> boundary_face = single_boundary_face(mesh, across);
  const std::vector<char> pinned = pinned_vertices(mesh, domain);
  const Csr around = vertex_hexes(mesh);
  std::vector<char> on_interface(mesh.vertices.size(), 0);
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (int f = 0; f < 6; ++f)
      if (across[e * 6 + f] >= 0 && mesh.region[across[e * 6 + f]] != mesh.region[e])
        for (uint32_t v : face_ids(mesh.hexes[e], f)) on_interface[v] = 1;
  const std::vector<Candidate> candidates =
      find_candidates(mesh, across, boundary_face, pinned, around, options.max_angle_degrees);
  stats.candidates = static_cast<int64_t>(candidates.size());

  // Each hex may end as low as min(its value before, max(min_quality, the mesh's minimum before)).
  const GateRule rule{true, std::max(options.min_quality, stats.min_scaled_jacobian_before)};
  auto passes = [&](const Hex& h, double before, int64_t& inverted, int64_t& quality) {
    const GateVerdict v = judge_hex(points_of(mesh, h), rule.limits(before));
    if (v == GateVerdict::Invalid) return ++inverted, false;
    if (v == GateVerdict::LowQuality) return ++quality, false;
    return true;
  };
  // made_hanging: F's nodes of the merges so far; in_merge: every vertex of their pairs; merged: their hexes.
  std::vector<char> made_hanging(mesh.vertices.size(), 0), in_merge(mesh.vertices.size(), 0);
  std::vector<char> merged_hex(mesh.hexes.size(), 0), removed(mesh.hexes.size(), 0);
  std::vector<uint32_t> touched;
  std::vector<double> touched_before;
  for (const Candidate& c : candidates) {
    check_cancelled();
    const Hex ha = mesh.hexes[c.a], hb = mesh.hexes[c.b];
    const auto f = face_ids(ha, c.face_a);
    // One level of constraints: no hex holding a node made hanging is merged again (so a merged hex never has a
    // hanging corner and no node gets a second master edge), and no node of an earlier merge moves (so its
    // constraints keep holding and its hexes keep their shape).
    if (merged_hex[c.a] || merged_hex[c.b] ||
        std::any_of(ha.begin(), ha.end(), [&](uint32_t v) { return made_hanging[v]; }) ||
        std::any_of(hb.begin(), hb.end(), [&](uint32_t v) { return made_hanging[v]; }) ||
        std::any_of(f.begin(), f.end(), [&](uint32_t v) { return in_merge[v]; })) {
      ++stats.skipped_adjacent;
      continue;
    }
    if (!tags.empty() && std::any_of(f.begin(), f.end(), [&](uint32_t v) { return tags[v] != FeatureTag::Smooth; })) {
      ++stats.refused_feature;
      continue;
    }
    // The merged hex: a's corners with each corner on F replaced by b's corner across from it.
    Hex merged = ha;
    std::array<std::array<uint32_t, 2>, 4> masters;  // per node of F: its long edge
    std::array<Vec3, 4> target;
    for (int i = 0, k = 0; i < 8; ++i) {
      if (!contains(f, ha[i])) continue;
      merged[i] = across_edge(hb, local_index(hb, ha[i]), f);
      masters[k] = {across_edge(ha, i, f), merged[i]};
      target[k] = 0.5 * (mesh.vertices[masters[k][0]] + mesh.vertices[masters[k][1]]);
      ++k;
    }
    Hex sorted = merged;  // 8 distinct corners (two hexes sharing a face share nothing else in a valid mesh)
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    std::array<uint32_t, 4> node;  // F's vertices in the order of `masters`
    for (int i = 0, k = 0; i < 8; ++i)
      if (contains(f, ha[i])) node[k++] = ha[i];
    bool near = true;
    for (int k = 0; k < 4; ++k)
      if (on_interface[node[k]] && surfaces.compare_distance(target[k], tolerance) == Sign::Positive) near = false;
    if (!near) {
      ++stats.refused_distance;
      continue;
    }
    // The hexes around the moved nodes, with their quality before the move.
    touched.clear();
    for (uint32_t v : node) {
      const auto [lo, hi] = around.of(v);
      for (const uint32_t* e = lo; e != hi; ++e)
        if (*e != c.a && *e != c.b && std::find(touched.begin(), touched.end(), *e) == touched.end()) touched.push_back(*e);
    }
    touched_before.clear();
    for (uint32_t e : touched) touched_before.push_back(scaled_jacobian(points_of(mesh, mesh.hexes[e])));
    const double merged_before = std::min(scaled_jacobian(points_of(mesh, ha)), scaled_jacobian(points_of(mesh, hb)));
    const double parts_volume = hex_volume(mesh.vertices, ha) + hex_volume(mesh.vertices, hb);
    std::array<Vec3, 4> old;
    for (int k = 0; k < 4; ++k) old[k] = mesh.vertices[node[k]], mesh.vertices[node[k]] = target[k];
    bool ok = passes(merged, merged_before, stats.refused_inverted, stats.refused_quality);
    for (size_t t = 0; ok && t < touched.size(); ++t)
      ok = passes(mesh.hexes[touched[t]], touched_before[t], stats.refused_inverted, stats.refused_quality);
    if (!ok) {
      for (int k = 0; k < 4; ++k) mesh.vertices[node[k]] = old[k];
      continue;
    }
    stats.volume_moved += std::abs(hex_volume(mesh.vertices, merged) - parts_volume);
    stats.max_angle_merged = std::max(stats.max_angle_merged, c.angle);
    mesh.hexes[c.a] = merged;
    merged_hex[c.a] = merged_hex[c.b] = removed[c.b] = 1;
    for (uint32_t v : ha) in_merge[v] = 1;
    for (uint32_t v : hb) in_merge[v] = 1;
    for (uint32_t v : f) made_hanging[v] = 1;
    for (int k = 0; k < 4; ++k) mesh.hanging.push_back({node[k], 2, {masters[k][0], masters[k][1], 0, 0}});
    stats.hanging_added += 4;
    ++stats.merged;
  }
  // Drop the absorbed hexes, keeping the order of the rest.
  size_t w = 0;
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    if (removed[e]) continue;
    mesh.hexes[w] = mesh.hexes[e];
    mesh.region[w] = mesh.region[e];
    if (!mesh.level.empty()) mesh.level[w] = mesh.level[e];
    ++w;
  }
  mesh.hexes.resize(w);
  mesh.region.resize(w);
  if (!mesh.level.empty()) mesh.level.resize(w);
  stats.min_scaled_jacobian_after = minimum_scaled_jacobian(mesh);
}

}  // namespace hexref
