// The whole of a file in memory, for every reader (hex meshes, surfaces, volumes and their data files).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace hexref {

// Error(Unreadable) naming the file when it cannot be opened, is not a regular file (a folder) or fails to read.
std::string read_whole_file(const std::string& path);

// The same bytes without a copy: the file mapped read-only (the readers of large meshes, where copying 100+ MB
// into a string and faulting its pages in cost more than parsing them). The same errors as read_whole_file.
// The mapping is private and read-only: the file must not be truncated while it is alive (as with any reader).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace hexref
