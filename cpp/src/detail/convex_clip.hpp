// Convex polyhedra (3-D) and polygons (2-D) cut by half-spaces: the clipped
// cells of the Voronoi / power diagrams, and the power cells of a union of
// balls (union_volume). No CGAL here.
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "shapequery/types.hpp"

namespace shapequery::detail {

using V3 = std::array<double, 3>;

inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct Plane {
  V3 n;
  double c;  // inside: n . x <= c
  index_t tag;
};

/// A convex polyhedron (3-D) or polygon (2-D, z = 0) with tagged faces.
struct Poly {
  int dim = 3;
  std::vector<V3> v;
  // 3-D: faces as vertex loops (CSR), counter-clockwise seen from outside.
  // 2-D: one loop (the polygon, counter-clockwise), tag k on edge (k, k+1).
  std::vector<int> loop;
  std::vector<int> loop_offsets{0};
  std::vector<index_t> tags;
  bool empty = false;

  void clear() {
    v.clear();
    loop.clear();
    loop_offsets.assign(1, 0);
    tags.clear();
    empty = false;
  }
};

inline Poly box_poly(int dim, const V3& lo, const V3& hi) {
  Poly p;
  p.dim = dim;
  if (dim == 2) {
    p.v = {{lo[0], lo[1], 0}, {hi[0], lo[1], 0}, {hi[0], hi[1], 0}, {lo[0], hi[1], 0}};
    p.loop = {0, 1, 2, 3};
    p.loop_offsets = {0, 4};
    p.tags = {-1, -1, -1, -1};
    return p;
  }
  for (int i = 0; i < 8; ++i)
    p.v.push_back({(i >> 2) ? hi[0] : lo[0], ((i >> 1) & 1) ? hi[1] : lo[1], (i & 1) ? hi[2] : lo[2]});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    p.loop.insert(p.loop.end(), q, q + 4);
    p.loop_offsets.push_back(static_cast<int>(p.loop.size()));
    p.tags.push_back(-1);
  }
  return p;
}

class Clipper {
 public:
  /// Cuts `p` by the plane; `eps` is the tolerance on n . x - c. False when
  /// nothing was cut off.
  bool clip(Poly& p, const Plane& h, double eps) {
    if (p.empty) return false;
    d_.resize(p.v.size());
    bool any_out = false, any_in = false;
    for (std::size_t i = 0; i < p.v.size(); ++i) {
      d_[i] = dot(h.n, p.v[i]) - h.c;
      any_out |= d_[i] > eps;
      any_in |= d_[i] < -eps;
    }
    if (!any_out) return false;
    if (!any_in) {
      p.empty = true;
      return true;
    }
    if (p.dim == 2) clip_2(p, h, eps);
    else clip_3(p, h, eps);
    return true;
  }

 private:
  int cut(Poly& p, int i, int j) {
    for (const auto& e : cache_)
      if ((e[0] == i && e[1] == j) || (e[0] == j && e[1] == i)) return e[2];
    const double t = std::clamp(d_[i] / (d_[i] - d_[j]), 0.0, 1.0);
    const V3 x = add(p.v[i], scale(sub(p.v[j], p.v[i]), t));
    p.v.push_back(x);
    const int id = static_cast<int>(p.v.size()) - 1;
    cache_.push_back({i, j, id});
    return id;
  }

  void clip_2(Poly& p, const Plane& h, double eps) {
    cache_.clear();
    loop_.clear();
    tags_.clear();
    const int k = p.loop_offsets[1];
    for (int e = 0; e < k; ++e) {
      const int a = p.loop[e], b = p.loop[(e + 1) % k];
      const bool ia = d_[a] <= eps, ib = d_[b] <= eps;
      if (ia) {
        loop_.push_back(a);
        tags_.push_back(p.tags[e]);
      }
      if (ia && !ib) {
        loop_.push_back(cut(p, a, b));
        tags_.push_back(h.tag);
      } else if (!ia && ib) {
        loop_.push_back(cut(p, a, b));
        tags_.push_back(p.tags[e]);
      }
    }
    if (loop_.size() < 3) {
      p.empty = true;
      return;
    }
    p.loop.swap(loop_);
    p.tags.swap(tags_);
    p.loop_offsets = {0, static_cast<int>(p.loop.size())};
  }

  /// Each cut face runs exit -> entry along the plane; the cap runs the other
  /// way. Chaining those reversed edges gives the cap with every edge matched
  /// (closed, outward) whatever the rounding of nearly coincident cut points.
  void clip_3(Poly& p, const Plane& h, double eps) {
    cache_.clear();
    links_.clear();
    loop_.clear();
    tags_.clear();
    offsets_.assign(1, 0);
    kind_.clear();
    const std::size_t n_faces = p.tags.size();
    for (std::size_t f = 0; f < n_faces; ++f) {
      const int first = p.loop_offsets[f], k = p.loop_offsets[f + 1] - first;
      const std::size_t start = loop_.size();
      for (int e = 0; e < k; ++e) {
        const int a = p.loop[first + e], b = p.loop[first + (e + 1) % k];
        const bool ia = d_[a] <= eps, ib = d_[b] <= eps;
        if (ia) {
          loop_.push_back(a);
          kind_.push_back(0);
        }
        if (ia != ib) {
          loop_.push_back(cut(p, a, b));
          kind_.push_back(ia ? 1 : 2);  // 1: exit, 2: entry
        }
      }
      const std::size_t size = loop_.size() - start;
      if (size >= 3) {
        for (std::size_t j = 0; j < size; ++j)
          if (kind_[start + j] == 1) {
            const std::size_t next = start + (j + 1) % size;
            if (kind_[next] == 2) link(loop_[next], loop_[start + j]);
          }
        offsets_.push_back(static_cast<int>(loop_.size()));
        tags_.push_back(p.tags[f]);
      } else {
        loop_.resize(start);
        kind_.resize(start);
      }
    }
    // The cap's cycles (one, unless rounding split it).
    for (const auto& e : cache_) {
      int v = e[2];
      if (next_of(v) < 0) continue;
      const std::size_t begin = loop_.size();
      for (std::size_t guard = 0; v >= 0 && guard <= cache_.size(); ++guard) {
        const int w = next_of(v);
        if (w < 0) break;
        loop_.push_back(v);
        unlink(v);
        v = w;
      }
      if (loop_.size() - begin >= 3) {
        offsets_.push_back(static_cast<int>(loop_.size()));
        tags_.push_back(h.tag);
      } else {
        loop_.resize(begin);
      }
    }
    if (tags_.size() < 4) {
      p.empty = true;
      return;
    }
    p.loop.swap(loop_);
    p.loop_offsets.swap(offsets_);
    p.tags.swap(tags_);
  }

  // Cap edges, keyed by the cut point they leave (cut points are few).
  void link(int from, int to) { links_.push_back({from, to}); }
  int next_of(int v) const {
    for (const auto& l : links_)
      if (l.first == v) return l.second;
    return -1;
  }
  void unlink(int v) {
    for (auto& l : links_)
      if (l.first == v) {
        l = links_.back();
        links_.pop_back();
        return;
      }
  }

  std::vector<double> d_;
  std::vector<std::array<int, 3>> cache_;
  std::vector<int> loop_, offsets_;
  std::vector<index_t> tags_;
  std::vector<char> kind_;
  std::vector<std::pair<int, int>> links_;
};


}  // namespace shapequery::detail
