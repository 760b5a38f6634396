#include "io/read_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace hexref {

namespace {

[[noreturn]] void unreadable(const std::string& path, const std::string& why) {
  throw Error(ErrorKind::Unreadable, "cannot read " + path + ": " + why, path);
}

// Refuses what is not a regular file (a folder opens, but reads fail or mean nothing); returns its size.
size_t regular_file_size(int fd, const std::string& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) unreadable(path, "not a regular file");
  return st.st_size > 0 ? static_cast<size_t>(st.st_size) : 0;
}

}  // namespace

std::string read_whole_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(ErrorKind::Unreadable, "cannot open " + path + ": " + std::strerror(errno), path);
  size_t size = 0;
  try {
    size = regular_file_size(::fileno(f), path);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  std::string data;
  data.reserve(size);
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) unreadable(path, "I/O error");
  return data;
}

MappedFile::MappedFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorKind::Unreadable, "cannot open " + path + ": " + std::strerror(errno), path);
  try {
    size_ = regular_file_size(fd, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (size_ > 0) {
    // MAP_POPULATE maps the page cache's pages at once instead of one fault per page.
    data_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    const int error = errno;
    ::close(fd);
    if (data_ == MAP_FAILED) {
      data_ = nullptr;
      unreadable(path, std::strerror(error));
    }
    ::madvise(data_, size_, MADV_SEQUENTIAL);
  } else {
    ::close(fd);
  }
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(data_, size_);
}

}  // namespace hexref
