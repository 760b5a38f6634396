// Output of `hexref mesh --stop-after scaffold`: the scaffold as an ASCII VTU (VTK_HEXAHEDRON) with the cell-data
// arrays `cell` (the diagram cell, i.e. site, each hex came from) and `object` (that site's object, 1-based), and
// the JSON fields of the report's "scaffold" section (spec/report.md, spec/scaffold.md).
// Arithmetic: coordinates rounded from the exact scaffold to the nearest double, written with 17 digits.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "scaffold/build_scaffold.h"

namespace hexref::scaffold {

// Atomic (io/atomic_file.h): the file appears complete or not at all.
void write_scaffold_vtu(const std::string& path, const HexMesh& mesh, const std::vector<int32_t>& cell,
                        const std::vector<int32_t>& object);
nlohmann::json scaffold_json(const VoronoiScaffold& s);

}  // namespace hexref::scaffold
