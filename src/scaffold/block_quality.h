// Whether scaffold blocks are fit to be subdivided (issue 5 part 5): a block is as good as the lattice cells its
// tri-linear map makes. I-SCAF-SJ: the Verdict scaled Jacobian of each block's 4x4x4 sub-hexes (its lattice cells two
// levels down, whose corners sample the map inside too), minimised per block, is at least `min_quality`. An exactly
// positive block can still be nearly flat somewhere (measured: a radial hex of a cell whose vertex the degeneracy
// perturbation split into two 1e-7 apart had 0.0000), and its lattice cells then invert in the final split.
// Arithmetic: doubles (a quality measure; the mesh's positivity is decided exactly afterwards, I-JAC).
#pragma once
#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "quality/jacobian.h"

namespace hexref::scaffold {

constexpr double kMinBlockQuality = 0.05;

// The smallest sub-hex scaled Jacobian of block `b` (see above).
double block_quality(const HexMesh& blocks, size_t b);
double block_quality(const HexPoints& block);
InvariantReport check_block_quality(const HexMesh& blocks, double min_quality = kMinBlockQuality);

}  // namespace hexref::scaffold
