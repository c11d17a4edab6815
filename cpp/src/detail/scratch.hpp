// Scratch arrays for the passes that gather and scatter at random over
// tens of megabytes (per-worker accumulators, counting-sort counts and
// slots). Where the system allows (Linux with transparent huge pages in
// "madvise" mode, numpy's own choice for its large arrays) a large one is
// backed by 2 MiB pages: a random access then misses the TLB far less often
// (4 KiB pages cover 8 MiB of a 2,048-entry TLB) and the array faults in
// 512 times fewer pieces. Small arrays, and other systems, get the ordinary heap.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace shapequery::detail {

template <class T>
class ScratchArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_default_constructible_v<T>,
                "zeroed raw storage");

 public:
  /// Worth huge pages from this size on (numpy's threshold is 4 MiB too).
  static constexpr std::size_t huge_from = std::size_t{4} << 20;
  static constexpr std::size_t huge_page = std::size_t{2} << 20;

  ScratchArray() = default;
  /// n values, zeroed unless `zeroed` is false (for arrays whose every value is written).
  explicit ScratchArray(std::size_t n, bool zeroed = true) : size_(n) {
    const std::size_t bytes = std::max<std::size_t>(n * sizeof(T), 1);
    if (bytes >= huge_from) {
      const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
      data_ = static_cast<T*>(std::aligned_alloc(huge_page, rounded));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
      if (data_) madvise(data_, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
    } else {
      data_ = static_cast<T*>(std::malloc(bytes));
    }
    if (!data_) throw std::bad_alloc();
    if (zeroed) std::memset(static_cast<void*>(data_), 0, n * sizeof(T));
  }
  ScratchArray(ScratchArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(o.size_) {}
  ScratchArray& operator=(ScratchArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  ~ScratchArray() { std::free(data_); }

  T* get() { return data_; }
  const T* get() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace shapequery::detail
