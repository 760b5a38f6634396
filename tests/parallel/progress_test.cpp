// core/progress.h: a sink sees rate-limited fractions in (0, 1] from a parallel loop and one finish per stage;
// without a sink nothing is reported; the loop's results are the same either way.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "core/parallel.h"
#include "core/progress.h"

namespace hexref {
namespace {

struct RecordingSink : ProgressSink {
  std::vector<double> fractions;
  int finished = 0;
  std::atomic<int> inside{0};
  bool overlapped = false;
  void update(const char*, double f) override {
    if (inside.fetch_add(1) != 0) overlapped = true;  // calls must be serialised
    fractions.push_back(f);
    inside.fetch_sub(1);
  }
  void finish(const char*) override { ++finished; }
};

std::vector<uint64_t> squares(size_t n) {
  std::vector<uint64_t> out(n);
  Progress progress("squares", n);
  parallel_for(IndexRange(0, n, 64), [&](const IndexRange& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) out[i] = uint64_t(i) * i;
    progress.advance(r.size());
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // long enough for several reports
  });
  return out;
}

TEST(Progress, SinkSeesRateLimitedFractionsAndOneFinish) {
  const std::vector<uint64_t> silent = squares(64 * 200);
  RecordingSink sink;
  set_progress_sink(&sink);
  const std::vector<uint64_t> watched = squares(64 * 200);
  set_progress_sink(nullptr);
  EXPECT_EQ(watched, silent);
  EXPECT_EQ(sink.finished, 1);
  ASSERT_FALSE(sink.fractions.empty());
  EXPECT_LT(sink.fractions.size(), 200u);  // 200 chunks, at most one report per 100 ms
  for (double f : sink.fractions) {
    EXPECT_GT(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
  EXPECT_FALSE(sink.overlapped);
}

TEST(Progress, NoSinkNoReports) {
  RecordingSink sink;
  { Progress p("nothing", 10); p.advance(10); }  // no sink installed: nothing to see
  set_progress_sink(&sink);
  set_progress_sink(nullptr);
  { Progress p("after", 10); p.advance(10); }
  EXPECT_TRUE(sink.fractions.empty());
  EXPECT_EQ(sink.finished, 0);
}

}  // namespace
}  // namespace hexref
