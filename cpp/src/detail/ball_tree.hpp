// A bounding-box tree over balls (centres and radii; points are balls of
// radius 0): the spatial index of the union-of-balls queries. No CGAL here.
// Each node keeps the box of its centres and the range of its radii, which
// bound |x - c| - r over the node for pruning.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery::detail {

class BallTree {
 public:
  struct Node {
    double lo[3], hi[3];
    double rmin, rmax;
    index_t begin, end;  // range in the permuted arrays
    index_t left = -1, right = -1;
  };

  /// radii may be null (all 0).
  BallTree(const PointsView& centers, const double* radii) {
    const index_t n = centers.n;
    id_.resize(static_cast<std::size_t>(n));
    std::iota(id_.begin(), id_.end(), index_t{0});
    c_.resize(static_cast<std::size_t>(3 * n));
    r_.resize(static_cast<std::size_t>(n));
    if (n == 0) return;
    nodes_.reserve(static_cast<std::size_t>(2 * (n / leaf_size + 1)));
    build(centers, 0, n);
    for (index_t k = 0; k < n; ++k) {
      const double* p = centers.row(id_[k]);
      for (int d = 0; d < 3; ++d) c_[3 * k + d] = p[d];
      r_[k] = radii ? radii[id_[k]] : 0.0;
    }
    finish(0, radii, centers);
  }

  bool empty() const { return nodes_.empty(); }

  /// Distance range from x to the node's centre box: [near, far].
  static void box_range(const Node& nd, const double* x, double& near, double& far) {
    double a = 0, b = 0;
    for (int d = 0; d < 3; ++d) {
      const double lo = nd.lo[d] - x[d], hi = x[d] - nd.hi[d];
      const double gap = std::max({lo, hi, 0.0});
      const double span = std::max(std::abs(x[d] - nd.lo[d]), std::abs(x[d] - nd.hi[d]));
      a += gap * gap;
      b += span * span;
    }
    near = std::sqrt(a);
    far = std::sqrt(b);
  }

  /// Calls leaf(i, signed_gap) for every ball i with |x - c_i| - r_i in
  /// [lo, hi] (signed_gap = |x - c_i| - r_i); leaf returns false to stop.
  /// Returns false when stopped.
  template <class Leaf>
  bool visit_range(const double* x, double lo, double hi, Leaf&& leaf) const {
    if (nodes_.empty()) return true;
    index_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& nd = nodes_[stack[--top]];
      double near, far;
      box_range(nd, x, near, far);
      if (near - nd.rmax > hi || far - nd.rmin < lo) continue;
      if (nd.left < 0) {
        for (index_t k = nd.begin; k < nd.end; ++k) {
          const double g = gap(k, x);
          if (g >= lo && g <= hi && !leaf(id_[k], g)) return false;
        }
      } else {
        stack[top++] = nd.left;
        stack[top++] = nd.right;
      }
    }
    return true;
  }

  /// The ball minimising |x - c_i| - r_i (the signed distance from x to the
  /// ball), and that minimum; {-1, inf} for an empty tree.
  std::pair<index_t, double> nearest(const double* x) const {
    std::pair<index_t, double> best{-1, std::numeric_limits<double>::infinity()};
    if (nodes_.empty()) return best;
    std::pair<index_t, double> stack[128];
    int top = 0;
    stack[top++] = {0, -std::numeric_limits<double>::infinity()};
    while (top > 0) {
      const auto [node, bound] = stack[--top];
      if (bound >= best.second) continue;
      const Node& nd = nodes_[node];
      if (nd.left < 0) {
        for (index_t k = nd.begin; k < nd.end; ++k) {
          const double g = gap(k, x);
          if (g < best.second) best = {id_[k], g};
        }
        continue;
      }
      const double bl = lower(nodes_[nd.left], x), br = lower(nodes_[nd.right], x);
      // Nearer child last: popped first.
      if (bl < br) {
        if (br < best.second) stack[top++] = {nd.right, br};
        if (bl < best.second) stack[top++] = {nd.left, bl};
      } else {
        if (bl < best.second) stack[top++] = {nd.left, bl};
        if (br < best.second) stack[top++] = {nd.right, br};
      }
    }
    return best;
  }

 private:
  static constexpr index_t leaf_size = 8;

  double gap(index_t k, const double* x) const {
    const double dx = x[0] - c_[3 * k], dy = x[1] - c_[3 * k + 1], dz = x[2] - c_[3 * k + 2];
    return std::sqrt(dx * dx + dy * dy + dz * dz) - r_[k];
  }
  static double lower(const Node& nd, const double* x) {
    double a = 0;
    for (int d = 0; d < 3; ++d) {
      const double g = std::max({nd.lo[d] - x[d], x[d] - nd.hi[d], 0.0});
      a += g * g;
    }
    return std::sqrt(a) - nd.rmax;
  }

  index_t build(const PointsView& centers, index_t begin, index_t end) {
    const index_t self = static_cast<index_t>(nodes_.size());
    nodes_.push_back(Node{});
    Node nd{};
    nd.begin = begin;
    nd.end = end;
    for (int d = 0; d < 3; ++d) {
      nd.lo[d] = std::numeric_limits<double>::infinity();
      nd.hi[d] = -std::numeric_limits<double>::infinity();
    }
    for (index_t k = begin; k < end; ++k) {
      const double* p = centers.row(id_[k]);
      for (int d = 0; d < 3; ++d) {
        nd.lo[d] = std::min(nd.lo[d], p[d]);
        nd.hi[d] = std::max(nd.hi[d], p[d]);
      }
    }
    if (end - begin > leaf_size) {
      int axis = 0;
      for (int d = 1; d < 3; ++d)
        if (nd.hi[d] - nd.lo[d] > nd.hi[axis] - nd.lo[axis]) axis = d;
      const index_t mid = begin + (end - begin) / 2;
      std::nth_element(id_.begin() + begin, id_.begin() + mid, id_.begin() + end,
                       [&](index_t a, index_t b) {
                         return centers.row(a)[axis] < centers.row(b)[axis];
                       });
      nd.left = build(centers, begin, mid);
      nd.right = build(centers, mid, end);
    }
    nodes_[self] = nd;
    return self;
  }

  void finish(index_t node, const double*, const PointsView&) {
    // Radius ranges bottom-up (children have larger ids than their parent).
    for (index_t i = static_cast<index_t>(nodes_.size()) - 1; i >= 0; --i) {
      Node& nd = nodes_[i];
      if (nd.left < 0) {
        nd.rmin = std::numeric_limits<double>::infinity();
        nd.rmax = -std::numeric_limits<double>::infinity();
        for (index_t k = nd.begin; k < nd.end; ++k) {
          nd.rmin = std::min(nd.rmin, r_[k]);
          nd.rmax = std::max(nd.rmax, r_[k]);
        }
      } else {
        nd.rmin = std::min(nodes_[nd.left].rmin, nodes_[nd.right].rmin);
        nd.rmax = std::max(nodes_[nd.left].rmax, nodes_[nd.right].rmax);
      }
    }
    (void)node;
  }

  std::vector<index_t> id_;
  std::vector<double> c_, r_;
  std::vector<Node> nodes_;
};

}  // namespace shapequery::detail
