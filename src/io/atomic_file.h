// Atomic output: a file either appears complete under its final name or not at all.
//
// The data goes to `.<name>.tmp.<pid>` in the target's folder (same file system, so rename is atomic),
// is flushed and fsync'ed, and is then renamed onto the target. On any failure the temporary is removed,
// the target is left as it was, and an Error(WriteFailed) - or the writer's own exception - propagates.
#pragma once
#include <cstdio>
#include <functional>
#include <utility>
#include <string>
#include <vector>

namespace hexref {

// One pending output file. open() creates the temporary; commit() makes it the target.
// Destroying an uncommitted AtomicFile removes the temporary (the target is never touched).
// Several AtomicFiles can be prepared first and committed together, to keep related files consistent.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // opens the temporary; throws Error(WriteFailed)
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  // Flushes, fsyncs, closes and renames. Throws Error(WriteFailed) (and removes the temporary) on failure.
  void commit();
  // Closes and removes the temporary; idempotent, never throws.
  void abort() noexcept;

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;  // the stdio buffer (1 MiB), alive as long as file_
  bool done_ = false;
};

// All the outputs of one run appear together or not at all: while a CommitGroup is alive (one at a time, on the
// thread that runs the writers), AtomicFile::commit() syncs and closes its temporary but leaves the rename to the
// group, and remove_output() defers its removal. commit() then checks for a stop request (core/cancel.h) and
// renames every temporary onto its target with SIGINT/SIGTERM blocked, so a stop or an error at any earlier point
// leaves every target path as it was. Destroying an uncommitted group removes its temporaries.
class CommitGroup {
 public:
  CommitGroup();
  ~CommitGroup();
  CommitGroup(const CommitGroup&) = delete;
  CommitGroup& operator=(const CommitGroup&) = delete;
  void commit();  // throws Error(WriteFailed) (a rename failed), or the stop error before any rename
  // Used by AtomicFile and remove_output.
  void add_rename(std::string temp, std::string target);
  void add_removal(std::string target);

 private:
  std::vector<std::pair<std::string, std::string>> renames_;
  std::vector<std::string> removals_;
  bool done_ = false;
};

// Removes `path` (a stale companion file), at the group's commit when a CommitGroup is alive.
void remove_output(const std::string& path);

// Runs `writer` on a temporary next to `path` and renames it onto `path` when everything succeeded.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& writer);

// The temporary name used for `path` (exposed for tests).
std::string atomic_temp_path(const std::string& path);

}  // namespace hexref
