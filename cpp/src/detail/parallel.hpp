// Fork-join over index ranges with std::thread: no pool, no global state.
// Small inputs run inline; large ones split across the machine's cores.
// Built on it: scatter-adds and a stable counting sort.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <memory>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "detail/cancel.hpp"
#include "detail/scratch.hpp"
#include "shapequery/types.hpp"

namespace shapequery::detail {

/// Workers worth starting for `work` items: one per core, at most one per
/// `grain` items (threads cost tens of microseconds to start).
/// SHAPEQUERY_NUM_THREADS, when set to a positive number, replaces the core count.
inline int worker_count(index_t work, index_t grain = index_t{1} << 16) {
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (const char* cap = std::getenv("SHAPEQUERY_NUM_THREADS")) {
    const long value = std::strtol(cap, nullptr, 10);
    if (value > 0) cores = static_cast<unsigned>(std::min<long>(value, 1024));
  }
  const index_t useful = std::max<index_t>(1, work / grain);
  return static_cast<int>(std::min<index_t>(cores, useful));
}

/// Calls fn(worker, begin, end) on `workers` contiguous slices of [0, n), the
/// first on the calling thread; rethrows the first exception a worker threw,
/// after joining them all. The workers see the caller's cancellation flag. A
/// worker the system cannot start (std::system_error: no memory for its stack,
/// a thread limit) has its slice run on the calling thread instead, with the
/// same worker number, so results do not change.
template <class Fn>
void parallel_for(index_t n, int workers, Fn&& fn) {
  if (workers <= 1 || n < 2) {
    fn(0, index_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(workers - 1));
  const auto slice = [&](int w) { return n * w / workers; };
  const auto run = [&](int w) {
    try {
      fn(w, slice(w), slice(w + 1));
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  const std::atomic<bool>* const flag = cancel_flag();
  int started = 1;
  for (; started < workers; ++started) {
    try {
      threads.emplace_back([&, w = started] {
        cancel_flag() = flag;
        run(w);
      });
    } catch (const std::system_error&) {
      break;
    }
  }
  run(0);
  for (int w = started; w < workers; ++w) run(w);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Scatter-add in parallel: fn(begin, end, accumulator) adds the items
/// [begin, end) into `accumulator` (result-sized, zeroed); worker 0 adds into
/// `result` itself (zeroed), the others into buffers of their own that are
/// summed into `result` afterwards. The summation order depends only on the
/// worker count. A result larger than the cache is scattered into scratch
/// (huge pages, see scratch.hpp) by worker 0 too and written once, in order,
/// by the sum: the same values, with far fewer TLB misses. Then
/// finish(row_begin, row_end) runs on rows of `width` values of the result,
/// right after their sum, while they are in cache (e.g. normalising).
template <class T, class Fn, class Finish>
void parallel_scatter(index_t n_items, std::vector<T>& result, int width, Fn&& fn,
                      Finish&& finish) {
  const auto rows = static_cast<index_t>(result.size()) / width;
  const int workers = worker_count(n_items);
  const int own = result.size() * sizeof(T) >= ScratchArray<T>::huge_from ? 0 : 1;
  if (workers <= 1 && own == 1) {
    fn(index_t{0}, n_items, result.data());
    parallel_for(rows, worker_count(rows),
                 [&](int, index_t begin, index_t end) { finish(begin, end); });
    return;
  }
  // buffers[w - own] is worker w's; with own == 1 worker 0 adds into result.
  std::vector<ScratchArray<T>> buffers(static_cast<std::size_t>(workers - own));
  parallel_for(n_items, workers, [&](int w, index_t begin, index_t end) {
    if (w < own) {
      fn(begin, end, result.data());
    } else {
      buffers[w - own] = ScratchArray<T>(result.size());
      fn(begin, end, buffers[w - own].get());
    }
  });
  parallel_for(rows, worker_count(rows), [&](int, index_t begin, index_t end) {
    for (const auto& buffer : buffers)
      for (index_t i = begin * width; i < end * width; ++i) result[i] += buffer[i];
    finish(begin, end);
  });
}

template <class T, class Fn>
void parallel_scatter(index_t n_items, std::vector<T>& result, Fn&& fn) {
  parallel_scatter(n_items, result, 1, std::forward<Fn>(fn), [](index_t, index_t) {});
}

/// A stable counting sort by integer keys in [0, n_keys) of the items
/// [0, n_items), on `workers` threads, each with the slice of the items that
/// parallel_for gives it. An item may have any number of keys (a face has one
/// per corner). Every worker counts its items' keys; a prefix sum in key
/// order, and in worker order within a key, turns the counts into each
/// worker's write positions; then every worker places its items, visiting
/// their keys in the order it counted them. So the items of a key keep their
/// order and the result does not depend on the worker count.
template <class Count>
class CountingSort {
 public:
  /// count(worker, begin, end, Count* counts) adds 1 to counts[key] for
  /// every key of the items [begin, end); `counts` is zeroed and n_keys long.
  template <class CountFn>
  CountingSort(index_t n_items, int workers, index_t n_keys, CountFn&& count)
      : n_items_(n_items),
        n_keys_(n_keys),
        // parallel_for runs fewer than 2 items on worker 0 alone
        next_(static_cast<std::size_t>(n_items < 2 ? 1 : std::max(workers, 1))) {
    parallel_for(n_items, n_workers(), [&](int w, index_t begin, index_t end) {
      next_[w] = ScratchArray<Count>(static_cast<std::size_t>(n_keys));
      count(w, begin, end, next_[w].get());
    });
    sum_counts();
  }

  /// n_keys + 1 values: the items of key k go to [starts()[k], starts()[k + 1]).
  std::vector<Count>& starts() { return starts_; }
  /// How many keys the items have in all.
  Count total() const { return starts_.back(); }

  /// place(worker, begin, end, Count* next) puts every key of the items
  /// [begin, end), in the order count saw them, at position next[key]++.
  /// Call it once.
  template <class PlaceFn>
  void place(PlaceFn&& fn) {
    parallel_for(n_items_, n_workers(), [&](int w, index_t begin, index_t end) {
      fn(w, begin, end, next_[w].get());
    });
    next_.clear();
  }

 private:
  int n_workers() const { return static_cast<int>(next_.size()); }

  // Exclusive prefix sums over (key, worker). In parallel they take two
  // passes over the counts (each block's total, then the sums): that beats
  // one serial pass only with 3 or more cores.
  void sum_counts() {
    const int workers = n_workers();
    starts_.resize(static_cast<std::size_t>(n_keys_) + 1);
    int blocks = worker_count(n_keys_, index_t{1} << 15);
    if (blocks < 3) blocks = 1;
    std::vector<index_t> block_total(static_cast<std::size_t>(blocks) + 1, 0);
    if (blocks > 1) {
      parallel_for(n_keys_, blocks, [&](int b, index_t begin, index_t end) {
        index_t total = 0;
        for (index_t k = begin; k < end; ++k)
          for (int w = 0; w < workers; ++w) total += next_[w][k];
        block_total[b + 1] = total;
      });
      for (int b = 0; b < blocks; ++b) block_total[b + 1] += block_total[b];
    }
    parallel_for(n_keys_, blocks, [&](int b, index_t begin, index_t end) {
      auto running = static_cast<Count>(block_total[b]);
      for (index_t k = begin; k < end; ++k) {
        starts_[k] = running;
        for (int w = 0; w < workers; ++w) {
          const Count here = next_[w][k];
          next_[w][k] = running;
          running += here;
        }
      }
      if (end == n_keys_) starts_[n_keys_] = running;  // the last block: the total
    });
  }

  index_t n_items_, n_keys_;
  std::vector<ScratchArray<Count>> next_;  // per worker: its counts, then where it writes next
  std::vector<Count> starts_;
};

/// Hints the cache to fetch the rows (`width` doubles each) of `rows` that the
/// corners of `face` index: mesh faces gather their corners from all over the
/// vertex array, and keeping several fetches in flight hides most of that
/// latency. Scatter kernels call it for their accumulators too.
inline void prefetch_face_rows(const MeshView& mesh, index_t face, const double* rows, int width) {
#if defined(__GNUC__) || defined(__clang__)
  if (face < mesh.n_faces) {
    const index_t* idx = mesh.indices + mesh.face_begin(face);
    const index_t k = mesh.face_size(face);
    // A row may straddle two cache lines (3 doubles at 24-byte strides): fetch both ends.
    for (index_t i = 0; i < k && i < 4; ++i) {
      const double* row = rows + width * idx[i];
      __builtin_prefetch(row);
      __builtin_prefetch(row + width - 1);
    }
  }
#else
  (void)mesh;
  (void)face;
  (void)rows;
  (void)width;
#endif
}

/// How many faces ahead visit_faces and the scatter kernels prefetch.
constexpr index_t prefetch_distance = 16;

}  // namespace shapequery::detail
