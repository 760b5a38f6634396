// Shaping the rounded scaffold's blocks before meshing on them (issue 5 part 5, beyond the paper): the radial hexes of
// Voronoi cells inherit the cells' corners, and a cell vertex whose three edges are nearly coplanar makes a block
// nearly flat there, below I-SCAF-SJ (measured on spot beside torus: 79 of 858 blocks). The blocks are a conforming hex
// mesh, so their points can move like any mesh vertex. A pattern search moves one point at a time (the points of the
// blocks below the target, worst block first; steps of 1/2 to 1/64 of the blocks' mean edge length towards the 26
// lattice neighbours, the free coordinates only; the best of the first step length that improves) and keeps a move only
// when the smallest block quality around the point (block_quality.h: sub-hexes two levels down, which sees a tri-linear
// map folding inside although its corners are positive) strictly rises and every block around it keeps its 8 corner
// determinants positive (exact). A point on the domain box moves only within its box face (box edges and corners stay),
// so the connectivity, the box boundary and I-SCAF-CONF stay as they were. (The mesh optimiser of smooth/, which judges
// a hex by its corners, was tried first: 79 -> 11 blocks below 0.05, and one block's interior folded, -0.016.) The
// moved blocks are no longer the literal radial split: the separation and star tests are about the diagram and its
// centres and were checked on it; meshing needs only conforming positive blocks (checked again after).
//
// Arithmetic: positions and objective in doubles; the positivity gate exact. Points are visited in a fixed order;
// the 26 moves of one step are tried in parallel and the first best kept: the same result for any thread count.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "scaffold/radial_scaffold.h"

namespace hexref::scaffold {

struct BlockShapingStats {
  int sweeps = 0;
  int64_t moves = 0;
  int blocks_below_target_before = 0, blocks_below_target_after = 0;
  double min_quality_before = 0, min_quality_after = 0;  // block_quality (block_quality.h), worst block
};

// Moves points of `blocks` while some block's quality is below `target`, at most `sweeps` passes.
// `progress` (optional) gets one line per sweep.
using ShapingProgress = std::function<void(const std::string&)>;
BlockShapingStats shape_blocks(HexMesh& blocks, const Box3& domain, double target, int sweeps,
                               const ShapingProgress& progress = {});

// Blocks below this are shaped; I-SCAF-SJ's bound (block_quality.h) is lower.
constexpr double kBlockShapingTarget = 0.2;
constexpr int kBlockShapingSweeps = 20;

// The exact scaffold made ready for meshing on it (the CLI and the tests use this one path): rounded to doubles,
// I-JAC on the rounded blocks (exact), shaped, I-JAC again, then I-SCAF-SJ. `blocks` is usable only when ok().
struct MeshingBlocks {
  HexMesh blocks;
  InvariantReport rounded_jacobians, shaped_jacobians, quality;
  BlockShapingStats shaping;
  bool ok() const { return rounded_jacobians.ok() && shaped_jacobians.ok() && quality.ok(); }
};
MeshingBlocks meshing_blocks(const ExactScaffold& scaffold, const Box3& domain, const ShapingProgress& progress = {});

}  // namespace hexref::scaffold
