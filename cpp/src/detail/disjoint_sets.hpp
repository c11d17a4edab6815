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
