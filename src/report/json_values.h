// The JSON of `hexref info --json` and of the mesh report (field names: spec/report.md).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref {

nlohmann::json objects_json(const LoadedInput& input, const std::vector<std::string>& read_notes);
nlohmann::json invariant_json(const InvariantReport& r);
// The certificate's counts (valid, invalid-corner, invalid-interior, degenerate) and the distortion minimum.
nlohmann::json validity_json(const JacobianSummary& q);
// parameters: what the user chose, as the CLI understood it (tolerance, levels, split, ...).
nlohmann::json mesh_report_json(const LoadedInput& input, const std::vector<std::string>& read_notes,
                                const MeshResult& result, const nlohmann::json& parameters);

}  // namespace hexref
