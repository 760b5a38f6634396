#include "io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "core/cancel.h"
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

CommitGroup* g_group = nullptr;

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
  if (g_group) {  // the group renames (or removes) the temporary
    done_ = true;
    g_group->add_rename(temp_path_, path_);
    return;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    err = errno;
    abort();
    fail(path_, "rename", err);
  }
  done_ = true;
  sync_folder(folder_of(path_));
}

CommitGroup::CommitGroup() {
  if (g_group) throw Error(ErrorKind::InvariantViolated, "nested CommitGroup");
  g_group = this;
}

CommitGroup::~CommitGroup() {
  if (g_group == this) g_group = nullptr;
  if (done_) return;
  for (const auto& r : renames_) ::unlink(r.first.c_str());
}

void CommitGroup::add_rename(std::string temp, std::string target) { renames_.emplace_back(std::move(temp), std::move(target)); }
void CommitGroup::add_removal(std::string target) { removals_.push_back(std::move(target)); }

void CommitGroup::commit() {
  g_group = nullptr;
  check_cancelled();  // a stop before this point: nothing at the targets (the destructor removes the temporaries)
  sigset_t stop, old;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  ::pthread_sigmask(SIG_BLOCK, &stop, &old);  // past the check, finish: the signal is handled after the renames
  for (size_t i = 0; i < renames_.size(); ++i) {
    if (std::rename(renames_[i].first.c_str(), renames_[i].second.c_str()) != 0) {
      const int err = errno;
      for (size_t j = i; j < renames_.size(); ++j) ::unlink(renames_[j].first.c_str());
      done_ = true;
      ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
      fail(renames_[i].second, "rename", err);
    }
    sync_folder(folder_of(renames_[i].second));
  }
  for (const std::string& r : removals_) ::unlink(r.c_str());
  done_ = true;
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

void remove_output(const std::string& path) {
  if (g_group) g_group->add_removal(path);
  else ::unlink(path.c_str());
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& writer) {
  AtomicFile out(path);
  writer(out.file());  // an exception leaves through ~AtomicFile, which removes the temporary
  out.commit();
}

}  // namespace hexref
