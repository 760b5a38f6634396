// Parallel loops over index ranges: the only place hexref names a threading library (spec/sanitizers.md).
//
// Two backends, chosen per process:
//  - Tbb: tbb::parallel_for, the production backend (work stealing, TBB's auto partitioner);
//  - StdThreads: plain std::threads that take fixed chunks [first + k * grain, ...) from an atomic counter. The
//    default in ThreadSanitizer builds (HEXREF_PARALLEL_STD_THREADS, set by -DHEXREF_TSAN=ON): Debian's libtbb.so is
//    not built with TSan, so TSan cannot see its synchronisation and reports every hand-over of data between TBB
//    workers as a race; std::thread creation and join are fully visible to it.
// The environment variable HEXREF_PARALLEL_BACKEND=tbb|std-threads overrides the default (read once).
//
// Results never depend on the backend or the thread count: the loop bodies write per-index results, and
// parallel_reduce computes one partial result per fixed chunk of `grain` indices (in both backends) and joins
// the partials in chunk order, so even a non-associative join (a floating sum) is deterministic.
// An exception thrown by a body (e.g. check_cancelled) stops the loop and is rethrown to the caller; a loop
// inside a loop body runs serially on the calling worker (StdThreads) or nests in TBB's pool (Tbb).
// Arithmetic: none.
#pragma once
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexref {

enum class ParallelBackend { Tbb, StdThreads };

ParallelBackend parallel_backend();
void set_parallel_backend(ParallelBackend backend);  // for tests; not while a loop runs
// The number of threads loops may use: the innermost live ThreadLimit, else the hardware concurrency.
int parallel_threads();

// Caps the threads of every loop while alive (`--threads N`); both backends honour it.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  int previous_;
  std::shared_ptr<void> tbb_control_;  // a tbb::global_control, kept out of this header
};

// A half-open index range [begin(), end()) and the chunk size its loop splits it into (tbb::blocked_range's shape).
class IndexRange {
 public:
  IndexRange(size_t first, size_t last, size_t grain = 1) : first_(first), last_(last), grain_(grain ? grain : 1) {}
  size_t begin() const { return first_; }
  size_t end() const { return last_; }
  size_t size() const { return last_ > first_ ? last_ - first_ : 0; }
  size_t grain() const { return grain_; }
  size_t chunks() const { return (size() + grain_ - 1) / grain_; }
  IndexRange chunk(size_t k) const {  // the k-th fixed chunk, k < chunks()
    const size_t b = first_ + k * grain_;
    return IndexRange(b, b + grain_ < last_ ? b + grain_ : last_, grain_);
  }

 private:
  size_t first_, last_, grain_;
};

namespace detail {
// Runs run_chunk(k) for every k in [0, chunks) on up to parallel_threads() std::threads (the caller included).
void run_chunks_std_threads(size_t chunks, const std::function<void(size_t)>& run_chunk);
// The same on TBB's pool, one task per chunk: no partitioner decides the chunks.
void run_chunks_tbb(size_t chunks, const std::function<void(size_t)>& run_chunk);
inline void run_chunks(size_t chunks, const std::function<void(size_t)>& run_chunk) {
  if (parallel_backend() == ParallelBackend::Tbb)
    run_chunks_tbb(chunks, run_chunk);
  else
    run_chunks_std_threads(chunks, run_chunk);
}
// The chunk size of the per-index loop in the StdThreads backend (TBB chooses its own).
inline constexpr size_t kDefaultGrain = 64;
}  // namespace detail

// body(r) for disjoint sub-ranges r covering `range`.
template <class Body>
void parallel_for(const IndexRange& range, const Body& body) {
  if (range.size() == 0) return;
  if (parallel_backend() == ParallelBackend::Tbb) {
    tbb::parallel_for(tbb::blocked_range<size_t>(range.begin(), range.end(), range.grain()),
                      [&](const tbb::blocked_range<size_t>& r) { body(IndexRange(r.begin(), r.end(), range.grain())); });
    return;
  }
  detail::run_chunks_std_threads(range.chunks(), [&](size_t k) { body(range.chunk(k)); });
}

// body(i) for every i in [first, last).
template <class Body>
void parallel_for(size_t first, size_t last, const Body& body) {
  if (last <= first) return;
  if (parallel_backend() == ParallelBackend::Tbb) {
    tbb::parallel_for(first, last, body);
    return;
  }
  parallel_for(IndexRange(first, last, detail::kDefaultGrain), [&](const IndexRange& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) body(i);
  });
}

// join(...join(join(init, chunk_0), chunk_1)..., chunk_last) with chunk_k = reduce_chunk(range.chunk(k), identity):
// the same chunks and join order in both backends and for every thread count.
template <class T, class ReduceChunk, class Join>
T parallel_reduce(const IndexRange& range, const T& identity, const ReduceChunk& reduce_chunk, const Join& join,
                  T init) {
  std::vector<T> partial(range.chunks(), identity);
  detail::run_chunks(partial.size(), [&](size_t k) { partial[k] = reduce_chunk(range.chunk(k), identity); });
  for (const T& p : partial) init = join(init, p);
  return init;
}

// The form of tbb::parallel_reduce (init doubles as the identity): for idempotent joins such as max and min.
template <class T, class ReduceChunk, class Join>
T parallel_reduce(const IndexRange& range, const T& init, const ReduceChunk& reduce_chunk, const Join& join) {
  return parallel_reduce(range, init, reduce_chunk, join, init);
}

}  // namespace hexref
