// The CLI's progress sink (core/progress.h): on a terminal, one stderr line redrawn in place ("\r"), e.g.
//   "  final split  42%  about 12 s left"
// shown once a stage has run for half a second (short stages do not flicker) and erased when it ends, so the
// stage lines and messages around it stay as they are. Installed only when stderr is a terminal and --quiet is
// not given: tests, CI and redirected output see nothing of it.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "core/progress.h"

namespace hexref::cli {

class TerminalProgress : public ProgressSink {
 public:
  explicit TerminalProgress(const std::vector<std::string>& args);  // installs itself when it applies
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void update(const char* stage, double fraction) override;
  void finish(const char* stage) override;

 private:
  bool installed_ = false;
  const char* stage_ = nullptr;
  std::chrono::steady_clock::time_point started_;
  bool shown_ = false;
};

}  // namespace hexref::cli
