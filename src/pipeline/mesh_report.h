// The JSON report of `hexref mesh` (field names: spec/report.md).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref {

// parameters: what the user chose (split, smoothing, ...); the values the run derived (tolerance, levels, domain)
// are added from `result`.
nlohmann::json mesh_report_json(const LoadedInput& input, const std::vector<std::string>& read_notes,
                                const MeshResult& result, const nlohmann::json& parameters);

}  // namespace hexref
