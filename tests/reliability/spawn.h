// Running `hexref` as a child process the test can signal: spawn, poll its CPU time and the files it creates,
// send signals, wait for it. Polling (never a fixed sleep) decides when the run is mid-way.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hexref::testing {

struct Child {
  pid_t pid = -1;
  std::filesystem::path output;  // stdout and stderr of the child
};

Child spawn_hexref(const std::vector<std::string>& args, const std::filesystem::path& output);
// Seconds of CPU time the child has used (user + system), or -1 once it has ended.
double cpu_seconds(pid_t pid);
bool running(pid_t pid);
// Polls every millisecond until `ready()` holds (true) or the child ended / `limit_seconds` passed (false).
template <class F>
bool poll_until(pid_t pid, F ready, double limit_seconds);
// Waits for the child; the exit code, or 128 + the signal that ended it.
int wait_exit_code(pid_t pid);
// The names in `dir` (sorted).
std::vector<std::string> entries(const std::filesystem::path& dir);

}  // namespace hexref::testing

#include <chrono>
#include <thread>

template <class F>
bool hexref::testing::poll_until(pid_t pid, F ready, double limit_seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    if (!running(pid)) return ready();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}
