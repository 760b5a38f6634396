// The whole of a file in memory, for every reader (hex meshes, surfaces, volumes and their data files).
#pragma once
#include <string>

namespace hexref {

// Error(Unreadable) naming the file when it cannot be opened, is not a regular file (a folder) or fails to read.
std::string read_whole_file(const std::string& path);

}  // namespace hexref
