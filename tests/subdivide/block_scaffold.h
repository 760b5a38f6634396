// A generated hex scaffold for tests of the block lattice (subdivide/lattice.h): the unit box split into 2x2x2
// blocks, its inner vertices moved (the centre anywhere, face centres within their box face, box-edge midpoints
// along their edge), each block's corner order turned by one of the cube's 24 rotations and the vertex ids
// shuffled, so the canonical frames of shared faces and edges are exercised in every relative orientation.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <random>

#include "subdivide/lattice.h"

namespace hexref::testing {

// The 24 proper rotations of the cube as permutations of the VTK corners.
inline std::vector<std::array<int, 8>> cube_rotations() {
  static constexpr int off[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<std::array<int, 8>> out;
  std::array<int, 3> axes = {0, 1, 2};
  do {
    const int parity = (axes == std::array<int, 3>{0, 1, 2} || axes == std::array<int, 3>{1, 2, 0} ||
                        axes == std::array<int, 3>{2, 0, 1}) ? 1 : -1;
    for (int flips = 0; flips < 8; ++flips) {
      const int sign = parity * ((__builtin_popcount(flips) % 2) ? -1 : 1);
      if (sign < 0) continue;
      std::array<int, 8> perm;
      for (int c = 0; c < 8; ++c) {
        int o[3];
        for (int a = 0; a < 3; ++a) o[a] = ((flips >> a) & 1) ? 1 - off[c][axes[a]] : off[c][axes[a]];
        for (int d = 0; d < 8; ++d)
          if (off[d][0] == o[0] && off[d][1] == o[1] && off[d][2] == o[2]) perm[c] = d;
      }
      out.push_back(perm);
    }
  } while (std::next_permutation(axes.begin(), axes.end()));
  return out;
}

struct BlockGrid {
  HexScaffold scaffold;
  std::array<int, 8> rotation_of_block[8];  // block b's corner c is the grid block's corner rotation[c]
};

inline BlockGrid skewed_blocks(uint64_t seed, double skew = 0.12) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-skew, skew);
  BlockGrid g;
  std::vector<Vec3> grid(27);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        Vec3 p{0.5 * i, 0.5 * j, 0.5 * k};
        // A coordinate moves only where the point is not on the box face normal to it.
        if (i == 1) p.x += u(rng);
        if (j == 1) p.y += u(rng);
        if (k == 1) p.z += u(rng);
        grid[i + 3 * j + 9 * k] = p;
      }
  std::vector<uint32_t> id(27);
  for (uint32_t v = 0; v < 27; ++v) id[v] = v;
  std::shuffle(id.begin(), id.end(), rng);
  g.scaffold.points.resize(27);
  for (uint32_t v = 0; v < 27; ++v) g.scaffold.points[id[v]] = grid[v];
  const auto rotations = cube_rotations();
  static constexpr int off[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int b = 0; b < 8; ++b) {
    const int bi = b & 1, bj = (b >> 1) & 1, bk = (b >> 2) & 1;
    const auto& rot = rotations[rng() % rotations.size()];
    Hex h;
    for (int c = 0; c < 8; ++c) {
      const int d = rot[c];
      h[c] = id[(bi + off[d][0]) + 3 * (bj + off[d][1]) + 9 * (bk + off[d][2])];
    }
    g.rotation_of_block[b] = rot;
    g.scaffold.hexes.push_back(h);
  }
  return g;
}

}  // namespace hexref::testing
