// The level-set options shared by `hexref mesh` and `hexref info` (paper S4, spec/levelset.md).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "input/load_input.h"

namespace hexref::cli {

// Appends the level-set options (--volume, --level-set, --iso, ...) to a command's options.
std::vector<OptionSpec> with_level_set_options(std::vector<OptionSpec> specs);
bool level_set_requested(const Args& args);

struct LevelSetLoad {
  LoadedInput input;
  nlohmann::json report;  // the "level_set" section of the JSON report
  std::vector<std::string> notes;
};

// Reads the volume (or samples the analytic level set), contours every isovalue, applies the component
// options, checks the expected topology, then validates and orients like surface files.
LevelSetLoad load_level_set(const Args& args);

// `hexref info --write-surface FILE` (once per isovalue, in --iso order): each isovalue's kept, validated and
// oriented surface (all its components in one file), so `hexref check MESH --surface FILE...` can compare a mesh's
// interfaces with the contoured surfaces. Usage errors (count, extension) are found before anything is written.
void check_write_surface_usage(const Args& args);
void write_level_set_surfaces(const std::vector<std::string>& files, const LoadedInput& input);

}  // namespace hexref::cli
