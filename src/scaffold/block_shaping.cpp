#include "scaffold/block_shaping.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "invariants/mesh_invariants.h"
#include "quality/jacobian.h"
#include "scaffold/block_quality.h"

namespace hexref::scaffold {

namespace {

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

  // The blocks around v with v at p: their smallest quality, or -2 when a corner is not positive (exact).
  double around(uint32_t v, const Vec3& p, std::vector<double>* each = nullptr) const {
    double worst = 2;
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
      HexPoints x = hex_points(m_, items_[i]);
      for (int k = 0; k < 8; ++k)
        if (m_.hexes[items_[i]][k] == v) x[k] = p;
      if (!corners_positive_exact(x)) return -2;
      const double q = block_quality(x);
      if (each) each->push_back(q);
      worst = std::min(worst, q);
    }
    return worst;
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
    for (double f : {0.25, 0.125, 0.0625, 0.03125}) {
      double best = base;
      Vec3 best_p = from;
      for (int a = 0; a < 3; ++a)
        for (double sign : {1.0, -1.0}) {
          if (!free_[v][a]) continue;
          Vec3 p = from;
          p[a] += sign * f * length;
          const double q = around(v, p);
          if (q > best) best = q, best_p = p;
        }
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

BlockShapingStats shape_blocks(HexMesh& blocks, const Box3& domain, double target, int sweeps) {
  BlockShapingStats stats;
  Shaper shaper(blocks, domain);
  auto measure = [&](double& worst, int& below) {
    worst = 1, below = 0;
    for (double q : shaper.quality()) worst = std::min(worst, q), below += q < target;
  };
  measure(stats.min_quality_before, stats.blocks_below_target_before);
  for (; stats.sweeps < sweeps; ++stats.sweeps) {
    const int64_t kept = shaper.sweep(target);
    if (kept == 0) break;
    stats.moves += kept;
  }
  measure(stats.min_quality_after, stats.blocks_below_target_after);
  return stats;
}

MeshingBlocks meshing_blocks(const ExactScaffold& scaffold, const Box3& domain) {
  MeshingBlocks out;
  out.blocks = to_hex_mesh(scaffold);
  out.rounded_jacobians = check_jacobians(out.blocks);
  if (!out.rounded_jacobians.ok()) return out;
  out.shaping = shape_blocks(out.blocks, domain, kBlockShapingTarget, kBlockShapingSweeps);
  out.shaped_jacobians = check_jacobians(out.blocks);  // the shaping's gate, checked again as the stage's invariant
  if (!out.shaped_jacobians.ok()) return out;
  out.quality = check_block_quality(out.blocks);
  return out;
}

}  // namespace hexref::scaffold
