// The subcommands of `hexref`. Each takes its arguments (after the subcommand name) and returns the exit code;
// hexref::Error propagates to main, which prints it and exits with its code.
#pragma once
#include <string>
#include <vector>

#include "input/load_input.h"

namespace hexref::cli {

int cmd_info(const std::vector<std::string>& args);
int cmd_mesh(const std::vector<std::string>& args);
int cmd_example(const std::vector<std::string>& args);
int cmd_check(const std::vector<std::string>& args);
int cmd_tet2hex(const std::vector<std::string>& args);
int cmd_compare(const std::vector<std::string>& args);

// Reads every file (several objects per file allowed), validates and orients them (S2-S7).
LoadedInput load_surfaces(const std::vector<std::string>& files, std::vector<std::string>& read_notes);
// The reading half of load_surfaces (no validation): (file, surface) pairs for prepare_objects.
// True when the path ends in .png (any case): the pictures' one format.
bool ends_with_png(const std::string& path);

std::vector<std::pair<std::string, SurfaceMesh>> read_surfaces(const std::vector<std::string>& files,
                                                               std::vector<std::string>& read_notes);

}  // namespace hexref::cli
