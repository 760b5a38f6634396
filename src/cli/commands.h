// The subcommands of `hexref`. Each takes its arguments (after the subcommand name) and returns the exit code;
// hexref::Error propagates to main, which prints it and exits with its code.
#pragma once
#include <string>
#include <vector>

namespace hexref::cli {

int cmd_info(const std::vector<std::string>& args);
int cmd_mesh(const std::vector<std::string>& args);
int cmd_example(const std::vector<std::string>& args);
int cmd_check(const std::vector<std::string>& args);
int cmd_tet2hex(const std::vector<std::string>& args);
int cmd_compare(const std::vector<std::string>& args);

// True when the path ends in .png (any case): the pictures' one format.
bool ends_with_png(const std::string& path);

}  // namespace hexref::cli
