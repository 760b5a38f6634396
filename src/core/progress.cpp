#include "core/progress.h"

#include <algorithm>
#include <chrono>
#include <mutex>

namespace hexref {

namespace {

std::atomic<ProgressSink*> g_sink{nullptr};
std::mutex g_sink_mutex;  // serialises the sink's calls (reports come from every worker)
constexpr int64_t kIntervalNs = 100'000'000;

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void set_progress_sink(ProgressSink* sink) { g_sink.store(sink, std::memory_order_relaxed); }

Progress::Progress(const char* stage, uint64_t total)
    : sink_(g_sink.load(std::memory_order_relaxed)), stage_(stage), total_(std::max<uint64_t>(total, 1)) {}

Progress::~Progress() {
  if (!sink_) return;
  std::lock_guard<std::mutex> lock(g_sink_mutex);
  sink_->finish(stage_);
}

void Progress::report(uint64_t done) {
  const int64_t now = now_ns();
  int64_t next = next_ns_.load(std::memory_order_relaxed);
  // One thread per interval wins the exchange and reports; the others return at once.
  if (now < next || !next_ns_.compare_exchange_strong(next, now + kIntervalNs, std::memory_order_relaxed)) return;
  std::lock_guard<std::mutex> lock(g_sink_mutex);
  sink_->update(stage_, std::min(1.0, double(done) / double(total_)));
}

}  // namespace hexref
