// `hexref mesh --stop-after scaffold`: builds the scaffold (cuboid: the box as one hex; voronoi: S10-S21,
// src/scaffold/) and writes it with its report instead of meshing. Returns the exit code.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref::cli {

// `hexref mesh --scaffold voronoi`: the Voronoi scaffold (S10-S21) rounded to doubles, to be subdivided. Its report
// section goes to `section`. Error(ScaffoldFailed) when a bound is hit or an invariant of the scaffold fails (also
// I-JAC on the rounded points: every corner determinant of the doubles positive, exact; and, after block shaping,
// I-SCAF-SJ: no block too flat to subdivide; scaffold/block_shaping.h meshing_blocks). max_sites: the site loop's
// bound (S19).
// `progress` (optional): the site loop's and the shaping's lines, for the terminal.
std::shared_ptr<const HexScaffold> voronoi_blocks(const PipelineInput& pin, nlohmann::json& section, int max_sites,
                                                  const std::function<void(const std::string&)>& progress = {});

int mesh_stop_after_scaffold(const Args& args, const LoadedInput& input, const std::vector<std::string>& notes,
                             const PipelineInput& pin, bool voronoi, nlohmann::json parameters);

}  // namespace hexref::cli
