// Surface files to validated, oriented objects: the readers (io/surface_readers.h), then S2-S7 (load_input.h).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/surface.h"
#include "input/load_input.h"

namespace hexref {

// Reads every file (several objects per file allowed): (file, surface) pairs for prepare_objects, no validation.
// One note per file for the report (format, polygons triangulated, vertices welded, unreferenced vertices dropped).
// Throws BadOption for no file, and the readers' errors.
std::vector<std::pair<std::string, SurfaceMesh>> read_surfaces(const std::vector<std::string>& files,
                                                               std::vector<std::string>& read_notes);
// read_surfaces, then prepare_objects.
LoadedInput load_surfaces(const std::vector<std::string>& files, std::vector<std::string>& read_notes);

}  // namespace hexref
