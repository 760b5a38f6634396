#include "core/cancel.h"

#include <signal.h>
#include <sys/time.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace hexref {

namespace {
double g_time_limit = 0;  // seconds, for the message
}  // namespace

namespace detail {

std::atomic<int> g_stop_request{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

void throw_cancelled() {
  switch (static_cast<StopRequest>(g_stop_request.load())) {
    case StopRequest::Interrupt: throw Error(ErrorKind::Interrupted, "interrupted by SIGINT; nothing written");
    case StopRequest::Terminate: throw Error(ErrorKind::Terminated, "terminated by SIGTERM; nothing written");
    case StopRequest::TimeLimit: {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", g_time_limit);
      throw Error(ErrorKind::TimeLimit, std::string("the time limit of ") + seconds + " s passed; nothing written");
    }
    case StopRequest::None: break;
  }
  throw Error(ErrorKind::Interrupted, "stopped");
}

}  // namespace detail

namespace {

extern "C" void on_stop_signal(int signo) {
  const int why = signo == SIGINT ? int(StopRequest::Interrupt) : int(StopRequest::Terminate);
  int expected = 0;
  if (!detail::g_stop_request.compare_exchange_strong(expected, why) && expected != int(StopRequest::TimeLimit)) {
    // A second SIGINT/SIGTERM: the user insists; the default action ends the process now.
    ::signal(signo, SIG_DFL);
    ::raise(signo);
  }
}

extern "C" void on_alarm(int) {
  int expected = 0;
  detail::g_stop_request.compare_exchange_strong(expected, int(StopRequest::TimeLimit));
}

}  // namespace

StopRequest stop_request() { return static_cast<StopRequest>(detail::g_stop_request.load()); }

void request_stop(StopRequest why) noexcept {
  int expected = 0;
  detail::g_stop_request.compare_exchange_strong(expected, int(why));
}

void clear_stop_request() noexcept { detail::g_stop_request.store(0); }

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

void arm_time_limit(double seconds) {
  g_time_limit = seconds;
  struct sigaction sa {};
  sa.sa_handler = on_alarm;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGALRM, &sa, nullptr);
  itimerval t{};
  if (seconds > 0) {
    const double whole = std::floor(seconds);
    t.it_value.tv_sec = static_cast<time_t>(whole);
    t.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
    if (t.it_value.tv_sec == 0 && t.it_value.tv_usec == 0) t.it_value.tv_usec = 1;
  }
  ::setitimer(ITIMER_REAL, &t, nullptr);
}

}  // namespace hexref
