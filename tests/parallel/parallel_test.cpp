// The parallel layer (core/parallel.h): both backends cover every index once, honour the thread limit, rethrow a
// body's exception, and reduce over the same fixed chunks in the same order, so a non-associative join (string
// concatenation, a floating sum) gives one answer for every backend and thread count. In ThreadSanitizer builds
// only the std::thread backend runs (TSan cannot see inside the uninstrumented libtbb.so; spec/sanitizers.md).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel.h"

namespace hexref {
namespace {

std::vector<ParallelBackend> backends() {
#ifdef HEXREF_PARALLEL_STD_THREADS
  return {ParallelBackend::StdThreads};
#else
  return {ParallelBackend::Tbb, ParallelBackend::StdThreads};
#endif
}

const char* name(ParallelBackend b) { return b == ParallelBackend::Tbb ? "tbb" : "std-threads"; }

// Selects a backend for one test and restores the previous one.
struct BackendScope {
  ParallelBackend previous = parallel_backend();
  explicit BackendScope(ParallelBackend b) { set_parallel_backend(b); }
  ~BackendScope() { set_parallel_backend(previous); }
};

TEST(Parallel, FixedChunksCoverTheRangeInOrder) {
  const IndexRange r(5, 5 + 1000, 64);
  ASSERT_EQ(r.chunks(), 16u);  // 15 full chunks and one of 40
  size_t next = 5;
  for (size_t k = 0; k < r.chunks(); ++k) {
    EXPECT_EQ(r.chunk(k).begin(), next);
    next = r.chunk(k).end();
    EXPECT_EQ(r.chunk(k).size(), k + 1 < r.chunks() ? 64u : 40u);
  }
  EXPECT_EQ(next, 1005u);
  EXPECT_EQ(IndexRange(3, 3, 8).chunks(), 0u);
  EXPECT_EQ(IndexRange(0, 10, 0).grain(), 1u);  // grain 0 means 1, as in TBB
}

TEST(Parallel, EveryIndexOnceInBothForms) {
  for (ParallelBackend b : backends())
    for (int threads : {1, 2, 3}) {
      const BackendScope scope(b);
      const ThreadLimit limit(threads);
      for (size_t n : {size_t(0), size_t(1), size_t(63), size_t(64), size_t(65), size_t(10007)}) {
        std::vector<std::atomic<int>> seen_index(n), seen_range(n);
        parallel_for(size_t(0), n, [&](size_t i) { seen_index[i].fetch_add(1); });
        parallel_for(IndexRange(0, n, 100), [&](const IndexRange& r) {
          EXPECT_LE(r.size(), 100u);
          for (size_t i = r.begin(); i != r.end(); ++i) seen_range[i].fetch_add(1);
        });
        for (size_t i = 0; i < n; ++i) {
          ASSERT_EQ(seen_index[i].load(), 1) << name(b) << " threads " << threads << " n " << n << " i " << i;
          ASSERT_EQ(seen_range[i].load(), 1) << name(b) << " threads " << threads << " n " << n << " i " << i;
        }
      }
    }
}

TEST(Parallel, ReduceJoinsFixedChunksInOrder) {
  // Concatenation is associative but not commutative: the chunk order shows. The floating sum is neither.
  const size_t n = 5000;
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = 1.0 / double(i + 1) * (i % 3 == 0 ? 1e8 : 1e-8);
  std::string expected_order;
  for (size_t k = 0; k < IndexRange(0, n, 256).chunks(); ++k) expected_order += std::to_string(k) + ",";
  double expected_sum = 0;
  for (size_t k = 0; k < IndexRange(0, n, 256).chunks(); ++k) {
    double s = 0;
    const IndexRange c = IndexRange(0, n, 256).chunk(k);
    for (size_t i = c.begin(); i != c.end(); ++i) s += x[i];
    expected_sum += s;
  }
  for (ParallelBackend b : backends())
    for (int threads : {1, 2, 4}) {
      const BackendScope scope(b);
      const ThreadLimit limit(threads);
      const std::string order = parallel_reduce(
          IndexRange(0, n, 256), std::string(),
          [&](const IndexRange& r, std::string s) { return s + std::to_string(r.begin() / 256) + ","; },
          [](const std::string& a, const std::string& c) { return a + c; });
      EXPECT_EQ(order, expected_order) << name(b) << " threads " << threads;
      const double sum = parallel_reduce(
          IndexRange(0, n, 256), 0.0,
          [&](const IndexRange& r, double s) {
            for (size_t i = r.begin(); i != r.end(); ++i) s += x[i];
            return s;
          },
          [](double a, double c) { return a + c; });
      EXPECT_EQ(sum, expected_sum) << name(b) << " threads " << threads;  // bit for bit
      // init is joined first, the identity starts each chunk.
      EXPECT_EQ(parallel_reduce(IndexRange(0, 4, 1), std::string(), [](const IndexRange& r, std::string s) {
                  return s + char('a' + r.begin());
                }, [](const std::string& a, const std::string& c) { return a + c; }, std::string(">")),
                ">abcd");
    }
}

TEST(Parallel, ThreadLimitCapsTheStdThreads) {
  const BackendScope scope(ParallelBackend::StdThreads);
  for (int threads : {1, 2}) {
    const ThreadLimit limit(threads);
    EXPECT_EQ(parallel_threads(), threads);
    std::mutex m;
    std::set<std::thread::id> ids;
    parallel_for(IndexRange(0, 64, 1), [&](const IndexRange&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // lets a second thread take a chunk
      const std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    });
    EXPECT_LE(ids.size(), size_t(threads));
    if (threads == 1) {
      EXPECT_EQ(*ids.begin(), std::this_thread::get_id());  // the caller, no new thread
    }
  }
  {
    const ThreadLimit outer(3);
    { const ThreadLimit inner(1); EXPECT_EQ(parallel_threads(), 1); }
    EXPECT_EQ(parallel_threads(), 3);  // restored
  }
}

TEST(Parallel, BodyExceptionReachesTheCaller) {
  for (ParallelBackend b : backends()) {
    const BackendScope scope(b);
    const ThreadLimit limit(2);
    std::atomic<int> ran{0};
    EXPECT_THROW(parallel_for(size_t(0), size_t(100000), [&](size_t i) {
                   ran.fetch_add(1);
                   if (i == 777) throw std::runtime_error("stop");
                 }),
                 std::runtime_error)
        << name(b);
    // The layer is usable afterwards.
    std::atomic<size_t> sum{0};
    parallel_for(size_t(0), size_t(1000), [&](size_t i) { sum.fetch_add(i); });
    EXPECT_EQ(sum.load(), 999u * 1000u / 2);
  }
}

TEST(Parallel, LoopInsideALoopBody) {
  for (ParallelBackend b : backends()) {
    const BackendScope scope(b);
    const ThreadLimit limit(2);
    std::vector<std::atomic<int>> cell(40 * 50);
    parallel_for(size_t(0), size_t(40), [&](size_t i) {
      parallel_for(size_t(0), size_t(50), [&](size_t j) { cell[i * 50 + j].fetch_add(1); });
    });
    for (const auto& c : cell) ASSERT_EQ(c.load(), 1) << name(b);
  }
}

}  // namespace
}  // namespace hexref
