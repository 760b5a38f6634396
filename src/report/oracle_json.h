// The JSON of the oracle: `hexref check --json` and `hexref compare --json` (spec/report.md), shared by the CLI and
// the public API (include/hexref/check.h) so that both print the same report.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/hex_mesh.h"
#include "invariants/check_mesh.h"
#include "tet2hex/mesh_summary.h"

namespace hexref {

// file: the mesh's name in the report; with_surfaces: the check had surfaces (then the distances are reported).
nlohmann::json check_json(const std::string& file, const HexMesh& mesh, const CheckMeshResult& result, bool with_surfaces);
// Both meshes' summaries (mesh_summary.h) side by side, and whether both pass every invariant.
nlohmann::json compare_json(const std::string& file_a, const MeshSummary& a, const std::string& file_b,
                            const MeshSummary& b, bool with_surfaces);

}  // namespace hexref
