// The resource guard of `hexref mesh`: the elements and the peak memory a run will need, estimated from the
// levels, the split mode, the domain and the input surfaces BEFORE anything level-dependent is allocated, so that
// an over-ambitious tolerance is refused (Error ResourceLimit, exit 3) instead of being killed for memory.
//
// Model (calibrated against measured runs; the constants, the runs and the measured ratio estimate/actual are in
// spec/resources.md): the cell tree's leaves have size c = domain side / 2^(levels-1) per axis. The boundary
// leaves are estimated by the expected number of such cells a surface crosses, B = sum over triangles of
// area * (|nx|/(cy cz) + |ny|/(cx cz) + |nz|/(cx cy)); the adaptive tree holds about kLeavesPerBoundary * B leaves
// (the 2:1 balance and the coarse cells around the surface), never more than the uniform tree's 8^(levels-1);
// every leaf becomes 8 hexes and every boundary leaf 8 more. Peak memory is a fixed base plus per-hex and
// per-input-triangle costs.
// Arithmetic: double (an estimate; no decision of the construction depends on it).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/surface.h"
#include "core/vec3.h"
#include "subdivide/cell_tree.h"

namespace hexref {

struct ResourceEstimate {
  int levels = 0;
  double boundary_leaves = 0;  // B above
  double leaves = 0;
  double hexes = 0;
  double bytes = 0;            // peak resident memory of the whole run
};

ResourceEstimate estimate_resources(const std::vector<const SurfaceMesh*>& surfaces, const Box3& domain, int levels,
                                    SplitMode split);

// The same model from a built cell tree's leaf counts: on a hex scaffold the cuboid's cell size does not apply (the
// lattice cells of small blocks are much finer; measured on spot beside torus: 12,014 hexes estimated before the
// tree, 3,579,016 made), so the pipeline checks again once the tree is there (spec/resources.md). `deeper` levels
// below the tree scale the counts by 4 per level (the leaves follow the surface's area).
ResourceEstimate estimate_from_tree(int levels, double leaves, double boundary_leaves, double triangles, int deeper = 0);

// `hexref tet2hex` (S89): TetGen makes 2.0-3.2 tets per domain volume / max_volume in the measured runs (about
// 550 bytes of peak memory per tet, TetGen and the 4 hexes per tet together): tets = 3.5 V / max_volume,
// hexes = 4 tets, bytes = 16 MiB + 600 per tet (spec/resources.md). levels is left 0.
ResourceEstimate estimate_tet2hex_resources(const Box3& domain, double max_volume);

// Physical memory (MemTotal), or the cgroup's memory.max when that is lower; 0 when unknown.
uint64_t physical_memory_bytes();
// The default --max-memory: half of physical_memory_bytes() (the machine is shared), 8 GiB when unknown.
uint64_t default_memory_limit();

// Throws Error(ResourceLimit) naming the estimate and the limit when estimate.bytes > limit (limit 0: no limit).
void check_memory_estimate(const ResourceEstimate& estimate, uint64_t limit);

// "1.5 GiB", "730 MiB": for messages.
std::string format_bytes(double bytes);

}  // namespace hexref
