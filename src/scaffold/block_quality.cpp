#include "scaffold/block_quality.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "quality/jacobian.h"

namespace hexref::scaffold {

namespace {
constexpr int kOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
constexpr int kSub = 4;

Vec3 trilinear(const HexPoints& p, double u, double v, double w) {
  Vec3 x;
  for (int c = 0; c < 8; ++c) {
    const double weight = (kOffset[c][0] ? u : 1 - u) * (kOffset[c][1] ? v : 1 - v) * (kOffset[c][2] ? w : 1 - w);
    x += weight * p[c];
  }
  return x;
}
}  // namespace

double block_quality(const HexMesh& blocks, size_t b) { return block_quality(hex_points(blocks, b)); }

double block_quality(const HexPoints& p) {
  // The (kSub + 1)^3 lattice points once; each sub-hex takes its corners from them.
  std::array<Vec3, (kSub + 1) * (kSub + 1) * (kSub + 1)> lattice;
  auto at = [](int i, int j, int k) { return (k * (kSub + 1) + j) * (kSub + 1) + i; };
  for (int k = 0; k <= kSub; ++k)
    for (int j = 0; j <= kSub; ++j)
      for (int i = 0; i <= kSub; ++i)
        lattice[at(i, j, k)] = trilinear(p, double(i) / kSub, double(j) / kSub, double(k) / kSub);
  double worst = scaled_jacobian(p);
  for (int k = 0; k < kSub; ++k)
    for (int j = 0; j < kSub; ++j)
      for (int i = 0; i < kSub; ++i) {
        HexPoints q;
        for (int c = 0; c < 8; ++c) q[c] = lattice[at(i + kOffset[c][0], j + kOffset[c][1], k + kOffset[c][2])];
        worst = std::min(worst, scaled_jacobian(q));
      }
  return worst;
}

InvariantReport check_block_quality(const HexMesh& blocks, double min_quality) {
  InvariantReport r;
  r.id = "I-SCAF-SJ";
  char text[160];
  std::snprintf(text, sizeof text, "every scaffold block's lattice cells two levels down have scaled Jacobian >= %g", min_quality);
  r.description = text;
  for (size_t b = 0; b < blocks.hexes.size(); ++b) {
    ++r.checked;
    const double q = block_quality(blocks, b);
    if (q >= min_quality) continue;
    std::snprintf(text, sizeof text, "block %zu: scaled Jacobian %.3g", b, q);
    r.add_violation(static_cast<int64_t>(b), text);
  }
  return r;
}

}  // namespace hexref::scaffold
