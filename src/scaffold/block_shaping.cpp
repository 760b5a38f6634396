#include "scaffold/block_shaping.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "invariants/mesh_invariants.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/block_quality.h"

namespace hexref::scaffold {

namespace {

// The 26 unit directions to the neighbours of a lattice point. Axis steps alone left spot beside torus with 11
// blocks below 0.05 (a flat corner often needs a move along no axis); these, with steps up to 1/2 of the mean edge,
// left none below 0.2 (measured).
const std::array<Vec3, 26> kDirections = [] {
  std::array<Vec3, 26> d;
  int n = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        if (i || j || k) d[n++] = (1.0 / std::sqrt(double(i * i + j * j + k * k))) * Vec3{double(i), double(j), double(k)};
  return d;
}();

class Shaper {
 public:
  Shaper(HexMesh& m, const Box3& domain) : m_(m), start_(m.vertices.size() + 1, 0), free_(m.vertices.size()) {
    for (const Hex& h : m.hexes)
      for (uint32_t v : h) ++start_[v + 1];
    for (size_t v = 0; v < m.vertices.size(); ++v) start_[v + 1] += start_[v];
    items_.resize(start_.back());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t b = 0; b < m.hexes.size(); ++b)
      for (uint32_t v : m.hexes[b]) items_[fill[v]++] = b;
    for (size_t v = 0; v < m.vertices.size(); ++v)
      for (int a = 0; a < 3; ++a)
        free_[v][a] = m.vertices[v][a] != domain.lo[a] && m.vertices[v][a] != domain.hi[a];
    quality_.resize(m.hexes.size());
    for (size_t b = 0; b < m.hexes.size(); ++b) quality_[b] = block_quality(m, b);
  }

  const std::vector<double>& quality() const { return quality_; }

  // One pass over the points of the blocks below `target`; returns the moves kept.
  int64_t sweep(double target) {
    std::vector<std::pair<double, uint32_t>> worst;
    for (uint32_t b = 0; b < quality_.size(); ++b)
      if (quality_[b] < target) worst.push_back({quality_[b], b});
    std::sort(worst.begin(), worst.end());
    std::vector<char> visited(m_.vertices.size(), 0);
    int64_t kept = 0;
    for (const auto& [q, b] : worst)
      for (uint32_t v : m_.hexes[b])
        if (!visited[v]) visited[v] = 1, kept += improve(v);
    return kept;
  }

 private:
  HexMesh& m_;
  std::vector<uint32_t> start_, items_;
  std::vector<std::array<bool, 3>> free_;
  std::vector<double> quality_;

  // The blocks around v with v at p: their smallest quality, or -2 when one is not certified valid (the move
  // gate's predicate: det J > 0 on the whole block, exact). Stops
  // at the first block not above `bound` (returning its quality): such a move cannot be the best one.
  double around(uint32_t v, const Vec3& p, double bound) const {
    double worst = 2;
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
      const double q = block_quality(moved(items_[i], v, p));
      if (q <= bound) return q;
      worst = std::min(worst, q);
    }
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i)
      if (!hex_valid(moved(items_[i], v, p))) return -2;
    return worst;
  }

  HexPoints moved(uint32_t block, uint32_t v, const Vec3& p) const {
    HexPoints x = hex_points(m_, block);
    for (int k = 0; k < 8; ++k)
      if (m_.hexes[block][k] == v) x[k] = p;
    return x;
  }

  bool improve(uint32_t v) {
    if (!free_[v][0] && !free_[v][1] && !free_[v][2]) return false;
    double base = 2, length = 0;
    int edges = 0;
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
      base = std::min(base, quality_[items_[i]]);
      const HexPoints x = hex_points(m_, items_[i]);
      for (int k = 0; k < 4; ++k) length += norm(x[k] - x[(k + 1) % 4]) + norm(x[k + 4] - x[(k + 1) % 4 + 4]) + norm(x[k] - x[k + 4]);
      edges += 12;
    }
    length /= edges;
    const Vec3 from = m_.vertices[v];
    for (double f : {0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625}) {
      std::array<Vec3, kDirections.size()> p;
      std::array<double, kDirections.size()> q;
      parallel_for(size_t{0}, kDirections.size(), [&](size_t d) {
        p[d] = from;
        for (int a = 0; a < 3; ++a)
          if (free_[v][a]) p[d][a] += f * length * kDirections[d][a];
        q[d] = p[d] == from ? -2 : around(v, p[d], base);
      });
      double best = base;  // the first best direction, whatever the thread count
      Vec3 best_p = from;
      for (size_t d = 0; d < kDirections.size(); ++d)
        if (q[d] > best) best = q[d], best_p = p[d];
      if (best > base) {
        m_.vertices[v] = best_p;
        for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) quality_[items_[i]] = block_quality(m_, items_[i]);
        return true;
      }
    }
    return false;
  }
};

}  // namespace

BlockShapingStats shape_blocks(HexMesh& blocks, const Box3& domain, double target, int sweeps,
                               const ShapingProgress& progress) {
  BlockShapingStats stats;
  Shaper shaper(blocks, domain);
  auto measure = [&](double& worst, int& below) {
    worst = 1, below = 0;
    for (double q : shaper.quality()) worst = std::min(worst, q), below += q < target;
  };
  measure(stats.min_quality_before, stats.blocks_below_target_before);
  for (; stats.sweeps < sweeps; ++stats.sweeps) {
    double worst;
    int below;
    measure(worst, below);
    if (below == 0) break;
    if (progress) {
      char line[120];
      std::snprintf(line, sizeof line, "block shaping: sweep %d, %d blocks below %g, worst %.4f", stats.sweeps + 1,
                    below, target, worst);
      progress(line);
    }
    const int64_t kept = shaper.sweep(target);
    if (kept == 0) break;
    stats.moves += kept;
  }
  measure(stats.min_quality_after, stats.blocks_below_target_after);
  return stats;
}

MeshingBlocks meshing_blocks(const ExactScaffold& scaffold, const Box3& domain, const ShapingProgress& progress) {
  MeshingBlocks out;
  out.blocks = to_hex_mesh(scaffold);
  out.rounded_jacobians = check_block_corners(out.blocks);
  if (!out.rounded_jacobians.ok()) return out;
  out.shaping = shape_blocks(out.blocks, domain, kBlockShapingTarget, kBlockShapingSweeps, progress);
  out.shaped_jacobians = check_jacobians(out.blocks);  // the certificate: the shaping's gate, checked as the stage's invariant
  if (!out.shaped_jacobians.ok()) return out;
  out.quality = check_block_quality(out.blocks);
  return out;
}

}  // namespace hexref::scaffold
