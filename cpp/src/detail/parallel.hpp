// Fork-join over index ranges with std::thread: no pool, no global state.
// Small inputs run inline; large ones split across the machine's cores.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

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
/// first on the calling thread; rethrows the first exception a worker threw.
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
  for (int w = 1; w < workers; ++w)
    threads.emplace_back([&, w] {
      try {
        fn(w, slice(w), slice(w + 1));
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  try {
    fn(0, index_t{0}, slice(1));
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Scatter-add in parallel: fn(begin, end, accumulator) adds the items
/// [begin, end) into `accumulator` (result-sized, zeroed); worker 0 adds into
/// `result` itself, the others into buffers of their own that are summed into
/// `result` afterwards. The summation order depends only on the worker count.
/// Then finish(row_begin, row_end) runs on rows of `width` values of the
/// result, right after their sum, while they are in cache (e.g. normalising).
template <class T, class Fn, class Finish>
void parallel_scatter(index_t n_items, std::vector<T>& result, int width, Fn&& fn,
                      Finish&& finish) {
  const auto rows = static_cast<index_t>(result.size()) / width;
  const int workers = worker_count(n_items);
  if (workers <= 1) {
    fn(index_t{0}, n_items, result.data());
    parallel_for(rows, worker_count(rows),
                 [&](int, index_t begin, index_t end) { finish(begin, end); });
    return;
  }
  std::vector<std::vector<T>> buffers(static_cast<std::size_t>(workers - 1));
  parallel_for(n_items, workers, [&](int w, index_t begin, index_t end) {
    if (w == 0) {
      fn(begin, end, result.data());
    } else {
      buffers[w - 1].assign(result.size(), T{});
      fn(begin, end, buffers[w - 1].data());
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
