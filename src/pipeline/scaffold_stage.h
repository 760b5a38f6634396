// The scaffold stage of a mesh run (S10-S22): the blocks the subdivision starts from. The Voronoi scaffold is built
// exactly (src/scaffold/), rounded to doubles, shaped and certified before the pipeline subdivides it; the cuboid is
// the domain box as one block. Library code: no printing; progress goes to an optional callback.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref {

// `--scaffold auto`'s bound on the Voronoi site loop (S19): the cuboid is waiting, and a scaffold of many sites makes
// a mesh far larger than the cuboid's at the same levels (the shared real models need 42-217 sites; spec/scaffold.md).
constexpr int kAutoMaxSites = 48;

// The Voronoi scaffold (S10-S21) rounded to doubles and shaped, to be subdivided. Its report section goes to
// `section`. Error(ScaffoldFailed) when a bound is hit or an invariant of the scaffold fails (also I-JAC on the
// rounded points: every corner determinant of the doubles positive, exact; after block shaping, every shaped block
// certified valid, and I-SCAF-SJ: no block too flat to subdivide; scaffold/block_shaping.h meshing_blocks).
// max_sites: the site loop's bound (S19). `progress` (optional): the site loop's and the shaping's lines.
std::shared_ptr<const HexScaffold> voronoi_blocks(const PipelineInput& pin, nlohmann::json& section, int max_sites,
                                                  const std::function<void(const std::string&)>& progress = {});

// `--stop-after scaffold`: the scaffold itself instead of a mesh.
struct ScaffoldOnly {
  HexMesh blocks;                // what meshing would use: the Voronoi blocks rounded and shaped; the cuboid: the box
  std::vector<int32_t> cell;     // per block: the diagram cell (site) it came from
  std::vector<int32_t> object;   // per block: that site's object, 1-based (the cuboid: 0)
  nlohmann::json section;        // the report's "scaffold" section (spec/report.md)
  size_t sites = 0, cells = 1, hexes = 1, points = 8;  // of the exact scaffold
  std::vector<InvariantReport> invariants;  // of the exact scaffold
  bool ok = false;  // every invariant holds and (Voronoi) the rounded and shaped blocks are certified valid
};
ScaffoldOnly scaffold_only(const PipelineInput& pin, bool voronoi);

}  // namespace hexref
