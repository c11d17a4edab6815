// Union-find with path halving; the smaller index becomes the root, so roots
// (and labels made from them) do not depend on the order of unions.
#pragma once

#include <numeric>
#include <vector>

#include "shapequery/types.hpp"

namespace shapequery::detail {

class DisjointSets {
 public:
  explicit DisjointSets(index_t n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), index_t{0});
  }
  index_t find(index_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(index_t a, index_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }
  bool is_root(index_t x) const { return parent_[x] == x; }

 private:
  std::vector<index_t> parent_;
};

}  // namespace shapequery::detail

#include <atomic>
#include <memory>

namespace shapequery::detail {

/// Union-find that several threads may unite in at once: roots are linked
/// with compare-and-swap, always the larger index under the smaller, so each
/// set's root ends as its smallest element whatever the interleaving.
class ConcurrentDisjointSets {
 public:
  explicit ConcurrentDisjointSets(index_t n)
      : parent_(new std::atomic<index_t>[static_cast<std::size_t>(n)]) {
    for (index_t i = 0; i < n; ++i) parent_[i].store(i, std::memory_order_relaxed);
  }
  index_t find(index_t x) {
    for (;;) {
      index_t p = parent_[x].load(std::memory_order_relaxed);
      if (p == x) return x;
      const index_t grand = parent_[p].load(std::memory_order_relaxed);
      if (grand != p) parent_[x].compare_exchange_weak(p, grand, std::memory_order_relaxed);
      x = grand;
    }
  }
  void unite(index_t a, index_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      index_t expected = a;  // link root a (the larger) under b, if a is still a root
      if (parent_[a].compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
    }
  }

 private:
  std::unique_ptr<std::atomic<index_t>[]> parent_;
};

}  // namespace shapequery::detail
