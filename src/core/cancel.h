// Cooperative cancellation: SIGINT, SIGTERM and the --time-limit deadline set one flag, and long loops and stages
// call check_cancelled() at their cancellation points, which throws Error(Interrupted) or Error(TimeLimit). The
// exception unwinds like any other error: the atomic writers remove their temporaries and nothing reaches a
// target path. Polling costs one relaxed atomic load.
// Arithmetic: none.
#pragma once
#include <atomic>

namespace hexref {

enum class StopRequest : int { None = 0, Interrupt = 1, Terminate = 2, TimeLimit = 3 };

namespace detail {
extern std::atomic<int> g_stop_request;
[[noreturn]] void throw_cancelled();
}  // namespace detail

// Throws Error(Interrupted) after SIGINT/SIGTERM, Error(TimeLimit) after the deadline; otherwise returns.
inline void check_cancelled() {
  if (detail::g_stop_request.load(std::memory_order_relaxed) != 0) [[unlikely]]
    detail::throw_cancelled();
}

StopRequest stop_request();
void request_stop(StopRequest why) noexcept;  // async-signal-safe; the first request wins
void clear_stop_request() noexcept;           // for tests

// Installs handlers for SIGINT and SIGTERM that request a stop; a second signal ends the process at once
// (default action). Call once, from the CLI.
void install_stop_signal_handlers();
// Requests StopRequest::TimeLimit after `seconds` of wall-clock time (SIGALRM through setitimer); 0 disarms.
void arm_time_limit(double seconds);

}  // namespace hexref
