// The lattice of a hex scaffold (subdivide/lattice.h) and the cell tree on it (cell_tree.h): on generated 2x2x2
// block scaffolds in every relative orientation of the blocks, a point shared by blocks has one key and one position
// whichever block computes it, distinct points have distinct keys (the blocks' lattices together are one 2^(l+1)
// lattice), every block's view of a shared point maps back to the same key, box-face points keep the box
// coordinate exactly, and the adaptive tree keeps the 2:1 rule across block boundaries (checked by brute force
// over every lattice point of every leaf).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <unordered_map>

#include "block_scaffold.h"
#include "core/error.h"
#include "subdivide/cell_tree.h"

namespace hexref {
namespace {

using testing::skewed_blocks;

const Box3 kUnit{{0, 0, 0}, {1, 1, 1}};

bool same_bits(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

TEST(BlockLattice, SharedPointsHaveOneKeyAndOnePositionAndDistinctPointsDistinctKeys) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const auto g = skewed_blocks(seed);
    const int levels = 3;
    const Lattice lattice(g.scaffold, kUnit, levels);
    const uint32_t n = lattice.n();
    std::unordered_map<uint64_t, Vec3> position;
    std::vector<BlockPoint> views;
    for (uint32_t b = 0; b < 8; ++b)
      for (uint32_t k = 0; k <= n; ++k)
        for (uint32_t j = 0; j <= n; ++j)
          for (uint32_t i = 0; i <= n; ++i) {
            const LatticeIndex p{i, j, k};
            const uint64_t key = lattice.key(b, p);
            const Vec3 x = lattice.point(b, p);
            auto [it, fresh] = position.try_emplace(key, x);
            if (!fresh) ASSERT_TRUE(same_bits(it->second, x)) << "seed " << seed << " block " << b;
            // Box faces: the coordinate is the box's exactly.
            for (int a = 0; a < 3; ++a)
              if (std::abs(x[a]) < 1e-12 || std::abs(x[a] - 1) < 1e-12) EXPECT_TRUE(x[a] == 0 || x[a] == 1);
            // Every view names the same point; a point inside its block has only its own view.
            lattice.representations(b, p, views);
            ASSERT_EQ(views.front().block, b);
            for (const BlockPoint& v : views) EXPECT_EQ(lattice.key(v.block, v.p), key);
            const bool inside = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
            if (inside) EXPECT_EQ(views.size(), 1u);
            EXPECT_EQ(lattice.on_shared_boundary(b, p), views.size() > 1);
          }
    // The 8 blocks' lattices form one (2n + 1)^3 lattice: exactly that many distinct keys.
    EXPECT_EQ(position.size(), size_t(2 * n + 1) * (2 * n + 1) * (2 * n + 1)) << "seed " << seed;
    // And as many distinct positions (no two keys name one point).
    std::map<std::array<double, 3>, int> distinct;
    for (const auto& [key, x] : position) ++distinct[{x.x, x.y, x.z}];
    EXPECT_EQ(distinct.size(), position.size());
  }
}

TEST(BlockLattice, ViewCountIsTheNumberOfBlocksHoldingThePoint) {
  const auto g = skewed_blocks(7);
  const Lattice lattice(g.scaffold, kUnit, 2);
  std::vector<BlockPoint> views;
  std::map<int, int> count_by_views;
  for (uint32_t b = 0; b < 8; ++b)
    for (uint32_t k = 0; k <= 4; ++k)
      for (uint32_t j = 0; j <= 4; ++j)
        for (uint32_t i = 0; i <= 4; ++i) {
          lattice.representations(b, {i, j, k}, views);
          ++count_by_views[static_cast<int>(views.size())];
        }
  // The global 9^3 lattice: a point with m coordinates on the middle planes is held by 2^m blocks, and counted once
  // per holding block: m = 3: 1 point, m = 2: 3 * 8, m = 1: 3 * 8 * 8, m = 0: 8^3.
  EXPECT_EQ(count_by_views[8], 1 * 8);
  EXPECT_EQ(count_by_views[4], 3 * 8 * 4);
  EXPECT_EQ(count_by_views[2], 3 * 8 * 8 * 2);
  EXPECT_EQ(count_by_views[1], 8 * 8 * 8);
  EXPECT_EQ(count_by_views[1] + count_by_views[2] + count_by_views[4] + count_by_views[8], 8 * 125);
}

TEST(BlockLattice, CellTreeKeepsTwoToOneAcrossBlocks) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const auto g = skewed_blocks(seed);
    const Lattice lattice(g.scaffold, kUnit, 5);
    // Refine around one point near the scaffold's centre vertex: the finest leaves there, coarse ones elsewhere.
    const Vec3 target{0.47, 0.52, 0.55};
    const CellTree tree(lattice, SplitMode::Adaptive, [&](uint32_t block, LatticeIndex lo, LatticeIndex hi) {
      const Box3 b = lattice.cell_bounds(block, lo, hi);
      return b.lo.x <= target.x && target.x <= b.hi.x && b.lo.y <= target.y && target.y <= b.hi.y &&
             b.lo.z <= target.z && target.z <= b.hi.z;
    });
    ASSERT_GT(tree.stats().leaves_per_level.back(), 0);
    // Brute force: the finest and coarsest leaf levels at every lattice point (any block) differ by at most 1.
    std::unordered_map<uint64_t, std::pair<int, int>> levels_at;
    for (int32_t leaf : tree.leaves()) {
      const Cell& c = tree.cells()[leaf];
      const uint32_t s = tree.size_of(c);
      for (uint32_t k = 0; k <= s; ++k)
        for (uint32_t j = 0; j <= s; ++j)
          for (uint32_t i = 0; i <= s; ++i) {
            const uint64_t key = lattice.key(c.block, {c.origin.i + i, c.origin.j + j, c.origin.k + k});
            auto [it, fresh] = levels_at.try_emplace(key, std::pair<int, int>{c.level, c.level});
            it->second.first = std::min<int>(it->second.first, c.level);
            it->second.second = std::max<int>(it->second.second, c.level);
          }
    }
    int worst = 0;
    for (const auto& [key, lv] : levels_at) worst = std::max(worst, lv.second - lv.first);
    EXPECT_LE(worst, 1) << "seed " << seed;
    EXPECT_GT(tree.stats().balance_splits, 0);
  }
}

TEST(BlockLattice, RefusesLevelsAndBlockCountsItCannotKey) {
  const auto g = skewed_blocks(3);
  EXPECT_THROW(Lattice(g.scaffold, kUnit, Lattice::kMaxBlockLevels + 1), Error);
  EXPECT_THROW(Lattice(HexScaffold{}, kUnit, 3), Error);
}

}  // namespace
}  // namespace hexref
