// Progress of long stages, for a person at a terminal: a stage reports how far it is (done of total), and the sink
// the CLI installs shows it (cli: a percentage and the time left on one redrawn stderr line, only on a terminal).
// Without a sink (the library's default, tests, CI, stderr not a terminal) a report costs one relaxed atomic
// load. With one, reports are rate-limited (at most one every 100 ms reaches the sink) and thread-safe: parallel
// loop bodies may call advance() from any thread. Progress only reads counters: results and their order never
// depend on it.
// Arithmetic: none (the time estimate is the sink's business).
#pragma once
#include <atomic>
#include <cstdint>

namespace hexref {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // `stage` stays valid until finish(stage); fraction in [0, 1]. Calls are serialised.
  virtual void update(const char* stage, double fraction) = 0;
  virtual void finish(const char* stage) = 0;  // the stage ended (done, failed or stopped)
};

// Installs the process-wide sink (nullptr: none). Not while a stage reports.
void set_progress_sink(ProgressSink* sink);

// One long stage: `total` units of work (leaves, vertices, steps, ...); advance() as they are done.
class Progress {
 public:
  Progress(const char* stage, uint64_t total);
  ~Progress();  // finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(uint64_t units = 1) {
    if (sink_) [[unlikely]]
      report(done_.fetch_add(units, std::memory_order_relaxed) + units);
  }

 private:
  void report(uint64_t done);
  ProgressSink* sink_;
  const char* stage_;
  uint64_t total_;
  std::atomic<uint64_t> done_{0};
  std::atomic<int64_t> next_ns_{0};  // steady-clock time before which reports are dropped
};

}  // namespace hexref
