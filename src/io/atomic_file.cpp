#include "io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"

namespace hexref {

namespace {

constexpr size_t kBufferSize = size_t(1) << 20;

std::string folder_of(const std::string& path) {
  size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw Error(ErrorKind::WriteFailed, "cannot write " + path + ": " + what + ": " + std::strerror(err), path);
}

// Makes the rename itself durable; failure here is not worth failing the write for (data is already synced).
void sync_folder(const std::string& folder) {
  int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

std::string atomic_temp_path(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string prefix = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return prefix + "." + name + ".tmp." + std::to_string(::getpid());
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_path_(atomic_temp_path(path_)) {
  if (path_.empty() || path_.back() == '/') fail(path_, "not a file name", EISDIR);
  int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path_, "cannot create " + temp_path_, errno);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    int err = errno;
    ::close(fd);
    ::unlink(temp_path_.c_str());
    fail(path_, "fdopen", err);
  }
  buffer_.resize(kBufferSize);
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
}

AtomicFile::~AtomicFile() { abort(); }

void AtomicFile::abort() noexcept {
  if (done_) return;
  done_ = true;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  ::unlink(temp_path_.c_str());
}

void AtomicFile::commit() {
  if (done_) fail(path_, "already finished", EINVAL);
  int err = 0;
  std::string step;
  if (std::fflush(file_) != 0 || std::ferror(file_)) {
    err = errno ? errno : EIO;
    step = "write";
  } else if (::fsync(::fileno(file_)) != 0) {
    err = errno;
    step = "fsync";
  }
  if (err) {
    abort();
    fail(path_, step, err);
  }
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) {
    err = errno;
    abort();
    fail(path_, "close", err);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    err = errno;
    abort();
    fail(path_, "rename", err);
  }
  done_ = true;
  sync_folder(folder_of(path_));
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& writer) {
  AtomicFile out(path);
  writer(out.file());  // an exception leaves through ~AtomicFile, which removes the temporary
  out.commit();
}

}  // namespace hexref
