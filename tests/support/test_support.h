// Helpers shared by the unit tests: where things are, scratch folders, running the CLI.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace hexref::testing {

std::filesystem::path source_dir();               // the repository root
std::filesystem::path shared_meshes_dir();        // ../shared/data/meshes, or empty when absent or HEXREF_SHARED_DATA=0
std::filesystem::path scratch_dir(const std::string& name);  // a fresh empty folder under the build tree

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs the built `hexref` binary with the given arguments (no shell quoting issues: each argument is quoted).
CommandResult run_hexref(const std::vector<std::string>& args);

void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);

}  // namespace hexref::testing
