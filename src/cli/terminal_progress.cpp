#include "cli/terminal_progress.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace hexref::cli {

namespace {

// "about 12 s left", "about 3 min left"; empty while the estimate would be noise (under 2% done).
std::string time_left(double elapsed, double fraction) {
  if (fraction < 0.02 || fraction >= 1) return "";
  const double left = elapsed * (1 - fraction) / fraction;
  char buf[48];
  if (left < 90) std::snprintf(buf, sizeof buf, "  about %.0f s left", std::max(1.0, left));
  else std::snprintf(buf, sizeof buf, "  about %.0f min left", left / 60);
  return buf;
}

}  // namespace

TerminalProgress::TerminalProgress(const std::vector<std::string>& args) {
  if (!::isatty(2) || std::find(args.begin(), args.end(), "--quiet") != args.end()) return;
  set_progress_sink(this);
  installed_ = true;
}

TerminalProgress::~TerminalProgress() {
  if (installed_) set_progress_sink(nullptr);
}

void TerminalProgress::update(const char* stage, double fraction) {
  const auto now = std::chrono::steady_clock::now();
  if (stage != stage_) {
    stage_ = stage;
    started_ = now;
    shown_ = false;
  }
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  if (elapsed < 0.5) return;
  std::fprintf(stderr, "\r\033[K  %s %3d%%%s", stage, int(fraction * 100), time_left(elapsed, fraction).c_str());
  std::fflush(stderr);
  shown_ = true;
}

void TerminalProgress::finish(const char* stage) {
  if (stage != stage_) return;
  if (shown_) std::fputs("\r\033[K", stderr), std::fflush(stderr);
  stage_ = nullptr;
  shown_ = false;
}

}  // namespace hexref::cli
