// JSON pieces shared by the reports of `hexref info`, `mesh`, `check` and `compare` and by the scaffold's report
// section (field names: spec/report.md). Below the pipeline: stages may use them.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/invariant_report.h"
#include "core/vec3.h"
#include "input/load_input.h"
#include "quality/jacobian.h"

namespace hexref {

nlohmann::json vec3_json(const Vec3& p);  // [x, y, z]
nlohmann::json objects_json(const LoadedInput& input, const std::vector<std::string>& read_notes);
nlohmann::json invariant_json(const InvariantReport& r);
// The certificate's counts (valid, invalid-corner, invalid-interior, degenerate) and the distortion minimum.
nlohmann::json validity_json(const JacobianSummary& q);

}  // namespace hexref
