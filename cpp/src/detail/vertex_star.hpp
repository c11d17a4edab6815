// The stars of a triangulation's vertices, as the dual diagram walks them:
// which simplices each vertex is in, and a vertex's star with the rings of
// cells around its edges. Shared by the diagram (detail/diagram.cpp) and its
// clipped cells (detail/clip_cells.cpp). No CGAL here.
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "detail/convex_clip.hpp"
#include "shapequery/delaunay.hpp"

namespace shapequery::detail {

/// Row i of the points as a 3-vector (z = 0 for 2-D points).
inline V3 row3(const PointsView& p, index_t i) {
  const double* r = p.row(i);
  return {r[0], r[1], p.dim == 3 ? r[2] : 0.0};
}

/// Incidence of vertices (input indices) and simplices, CSR, ascending simplices.
struct Incidence {
  std::vector<index_t> offsets, simplices;
};

/// The star of a vertex in a 3-D triangulation (its incident cells, ascending,
/// with their vertices and neighbours copied: the walks around its edges then
/// stay in cache instead of chasing cells through memory), and the rings of
/// cells around its edges.
class Star {
 public:
  Star(const Triangulation& t, const Incidence& inc) : t_(t), inc_(inc) {}

  void load(index_t a) {
    a_ = a;
    const index_t first = inc_.offsets[a];
    count_ = inc_.offsets[a + 1] - first;
    ids_ = inc_.simplices.data() + first;
    cs_.resize(static_cast<std::size_t>(count_));
    cn_.resize(static_cast<std::size_t>(count_));
    for (index_t j = 0; j < count_; ++j)
      for (int m = 0; m < 4; ++m) {
        cs_[j][m] = t_.simplices[4 * ids_[j] + m];
        cn_[j][m] = t_.neighbors[4 * ids_[j] + m];
      }
  }
  index_t size() const { return count_; }
  index_t cell(index_t j) const { return ids_[j]; }
  index_t vertex(index_t j, int m) const { return cs_[j][m]; }

  /// Appends the positions in the star (not cell ids) of the cells around
  /// edge (a, b), b a vertex of star cell s, counter-clockwise about a -> b;
  /// -1 first when the ring is open (a hull edge). Returns the count appended.
  index_t ring(index_t s, index_t b, std::vector<index_t>& out) {
    index_t x0 = -1, y0 = -1;
    int order[4] = {0, 0, 0, 0}, k_order = 2;  // positions of a, b, x0, y0 in the cell
    for (int m = 0; m < 4; ++m) {
      const index_t u = cs_[s][m];
      if (u == a_) order[0] = m;
      else if (u == b) order[1] = m;
      else {
        (x0 < 0 ? x0 : y0) = u;
        order[k_order++] = m;
      }
    }
    // The cell is positively oriented: (a, b, x0, y0) is too when that
    // permutation is even. Then walking from x0's side to y0's turns
    // counter-clockwise about a -> b; otherwise swap x0 and y0.
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inversions += order[i] > order[j];
    if (inversions % 2) std::swap(x0, y0);
    forward_.assign(1, s);
    bool open = false;
    index_t x = x0, y = y0, cur = s;
    for (index_t k = 0; k <= count_; ++k) {
      cur = step(cur, b, x, y);
      if (cur < 0) {
        open = true;
        break;
      }
      if (cur == s) break;
      forward_.push_back(cur);
    }
    back_.clear();
    if (open) {
      x = y0;
      y = x0;
      cur = s;
      for (index_t k = 0; k <= count_; ++k) {
        cur = step(cur, b, x, y);
        if (cur < 0) break;
        back_.push_back(cur);
      }
      out.push_back(-1);
    }
    out.insert(out.end(), back_.rbegin(), back_.rend());
    out.insert(out.end(), forward_.begin(), forward_.end());
    return static_cast<index_t>(forward_.size() + back_.size() + (open ? 1 : 0));
  }

 private:
  int pos(index_t j, index_t v) const {
    const auto& c = cs_[j];
    return c[0] == v ? 0 : (c[1] == v ? 1 : (c[2] == v ? 2 : 3));
  }
  /// Crosses the facet opposite x: the next cell holds a, b, y and a new z.
  index_t step(index_t cur, index_t b, index_t& x, index_t& y) const {
    const index_t cell = cn_[cur][pos(cur, x)];
    if (cell < 0) return -1;
    const auto next = static_cast<index_t>(std::lower_bound(ids_, ids_ + count_, cell) - ids_);
    if (next >= count_ || ids_[next] != cell) return -2;  // not a triangulation
    index_t z = -1;
    for (int m = 0; m < 4; ++m) {
      const index_t u = cs_[next][m];
      if (u != a_ && u != b && u != y) z = u;
    }
    x = y;
    y = z;
    return next;
  }

  const Triangulation& t_;
  const Incidence& inc_;
  index_t a_ = -1, count_ = 0;
  const index_t* ids_ = nullptr;
  std::vector<std::array<index_t, 4>> cs_, cn_;
  std::vector<index_t> forward_, back_;
};

}  // namespace shapequery::detail
