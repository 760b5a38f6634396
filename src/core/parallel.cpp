#include "core/parallel.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

#include "core/error.h"

namespace hexref {

namespace {

ParallelBackend initial_backend() {
  if (const char* env = std::getenv("HEXREF_PARALLEL_BACKEND")) {
    const std::string v = env;
    if (v == "tbb") return ParallelBackend::Tbb;
    if (v == "std-threads") return ParallelBackend::StdThreads;
    if (!v.empty())
      throw Error(ErrorKind::BadOption, "HEXREF_PARALLEL_BACKEND must be tbb or std-threads, not '" + v + "'");
  }
#ifdef HEXREF_PARALLEL_STD_THREADS
  return ParallelBackend::StdThreads;
#else
  return ParallelBackend::Tbb;
#endif
}

std::atomic<int>& backend_slot() {
  static std::atomic<int> slot{static_cast<int>(initial_backend())};
  return slot;
}

std::atomic<int> g_thread_limit{0};  // 0: no ThreadLimit alive
thread_local bool t_inside_loop = false;

}  // namespace

ParallelBackend parallel_backend() { return static_cast<ParallelBackend>(backend_slot().load(std::memory_order_relaxed)); }

void set_parallel_backend(ParallelBackend backend) { backend_slot().store(static_cast<int>(backend)); }

int parallel_threads() {
  const int limit = g_thread_limit.load(std::memory_order_relaxed);
  return limit > 0 ? limit : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ThreadLimit::ThreadLimit(int threads)
    : previous_(g_thread_limit.exchange(std::max(1, threads))),
      tbb_control_(std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                         static_cast<size_t>(std::max(1, threads)))) {}

ThreadLimit::~ThreadLimit() { g_thread_limit.store(previous_); }

namespace detail {

void run_chunks_std_threads(size_t chunks, const std::function<void(size_t)>& run_chunk) {
  const size_t workers = std::min(chunks, static_cast<size_t>(parallel_threads()));
  if (workers <= 1 || t_inside_loop) {  // nothing to share, or a loop inside a loop body: serial
    for (size_t k = 0; k < chunks; ++k) run_chunk(k);
    return;
  }
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto work = [&] {
    t_inside_loop = true;
    while (!failed.load(std::memory_order_relaxed)) {
      const size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= chunks) break;
      try {
        run_chunk(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true, std::memory_order_relaxed);
      }
    }
    t_inside_loop = false;
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  try {
    for (size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {  // no more threads to be had: the ones running (and the caller) do the rest
  }
  work();
  for (std::thread& t : pool) t.join();  // join: every write of the workers happens-before the return
  if (error) std::rethrow_exception(error);
}

void run_chunks_tbb(size_t chunks, const std::function<void(size_t)>& run_chunk) {
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, chunks, 1),
      [&](const tbb::blocked_range<size_t>& r) {
        for (size_t k = r.begin(); k != r.end(); ++k) run_chunk(k);
      },
      tbb::simple_partitioner());
}

}  // namespace detail

}  // namespace hexref
