#include "detail/diagram.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "detail/convex_clip.hpp"
#include "detail/parallel.hpp"
#include "detail/power_vertex.hpp"
#include "shapequery/error.hpp"

namespace shapequery::detail {

namespace {


V3 row3(const PointsView& p, index_t i) {
  const double* r = p.row(i);
  return {r[0], r[1], p.dim == 3 ? r[2] : 0.0};
}

/// Incidence of vertices (input indices) and simplices, CSR, ascending simplices.
struct Incidence {
  std::vector<index_t> offsets, simplices;
};

Incidence incidence(const Triangulation& t) {
  const int k = t.dim + 1;
  const index_t ns = t.n_simplices();
  Incidence inc;
  inc.offsets.assign(static_cast<std::size_t>(t.n_points) + 1, 0);
  for (index_t i = 0; i < k * ns; ++i) ++inc.offsets[t.simplices[i] + 1];
  for (index_t v = 0; v < t.n_points; ++v) inc.offsets[v + 1] += inc.offsets[v];
  inc.simplices.resize(static_cast<std::size_t>(k * ns));
  std::vector<index_t> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (index_t s = 0; s < ns; ++s)
    for (int i = 0; i < k; ++i) inc.simplices[fill[t.simplices[k * s + i]]++] = s;
  return inc;
}

/// The vertices in order of first appearance in the simplices. The cells are in
/// CGAL's memory order, which follows its spatial sort: walking the vertices
/// in this order keeps their stars in cache, where input order (often random)
/// would miss on nearly every cell.
std::vector<index_t> vertex_order(const Triangulation& t) {
  std::vector<char> seen(static_cast<std::size_t>(t.n_points), 0);
  std::vector<index_t> order;
  order.reserve(static_cast<std::size_t>(t.n_vertices));
  for (index_t v : t.simplices)
    if (!seen[v]) {
      seen[v] = 1;
      order.push_back(v);
    }
  return order;
}

/// (Weighted) circumcentre of every simplex: the point of equal power distance
/// |x - p|^2 - w to its vertices, solved relative to the first vertex (Cramer).
std::vector<double> circumcentres(const Triangulation& t, const PointsView& points,
                                  const double* weights) {
  const int d = t.dim, k = d + 1;
  const index_t ns = t.n_simplices();
  std::vector<double> out(static_cast<std::size_t>(d * ns));
  parallel_for(ns, worker_count(ns), [&](int, index_t begin, index_t end) {
    for (index_t s = begin; s < end; ++s) {
      const index_t* v = t.simplices.data() + k * s;
      const V3 a = row3(points, v[0]);
      const double wa = weights ? weights[v[0]] : 0.0;
      if (d == 2) {
        const V3 b = sub(row3(points, v[1]), a), c = sub(row3(points, v[2]), a);
        const double bb = dot(b, b) - (weights ? weights[v[1]] - wa : 0.0);
        const double cc = dot(c, c) - (weights ? weights[v[2]] - wa : 0.0);
        const double det = 2 * (b[0] * c[1] - b[1] * c[0]);
        out[2 * s] = a[0] + (c[1] * bb - b[1] * cc) / det;
        out[2 * s + 1] = a[1] + (b[0] * cc - c[0] * bb) / det;
      } else {
        // Nearly flat tetrahedra (nearly cospherical points) in quadruple precision.
        const double* corner[4];
        double w[4];
        for (int i = 0; i < 4; ++i) {
          corner[i] = points.row(v[i]);
          w[i] = weights ? weights[v[i]] : 0.0;
        }
        power_vertex(corner, weights ? w : nullptr, out.data() + 3 * s);
      }
    }
  });
  return out;
}

/// 2-D cells: the triangles around each vertex in counter-clockwise order.
void order_cells_2(const Triangulation& t, const Incidence& inc, std::vector<index_t>& cells) {
  parallel_for(t.n_points, worker_count(t.n_points, 1 << 14), [&](int, index_t begin, index_t end) {
    for (index_t v = begin; v < end; ++v) {
      const index_t first = inc.offsets[v], count = inc.offsets[v + 1] - first;
      if (count == 0) continue;
      const auto pos = [&](index_t f) {
        const index_t* s = t.simplices.data() + 3 * f;
        return s[0] == v ? 0 : (s[1] == v ? 1 : 2);
      };
      // Clockwise to the hull (or once around), then counter-clockwise.
      index_t f = inc.simplices[first];
      for (index_t step = 0; step < count; ++step) {
        const index_t cw = t.neighbors[3 * f + (pos(f) + 2) % 3];
        if (cw < 0 || cw == inc.simplices[first]) break;
        f = cw;
      }
      for (index_t j = 0; j < count; ++j) {
        cells[first + j] = f;
        f = t.neighbors[3 * f + (pos(f) + 1) % 3];
        if (f < 0) break;
      }
    }
  });
}

struct Ridges {
  std::vector<index_t> points, sizes, vertices;
  void append(const Ridges& o) {
    points.insert(points.end(), o.points.begin(), o.points.end());
    sizes.insert(sizes.end(), o.sizes.begin(), o.sizes.end());
    vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
  }
};

void ridges_2(const Triangulation& t, PowerDiagram& out) {
  const index_t ns = t.n_simplices();
  out.ridge_offsets.push_back(0);
  for (index_t s = 0; s < ns; ++s)
    for (int j = 0; j < 3; ++j) {
      const index_t nb = t.neighbors[3 * s + j];
      if (nb >= 0 && nb < s) continue;
      const index_t a = t.simplices[3 * s + (j + 1) % 3], b = t.simplices[3 * s + (j + 2) % 3];
      out.ridge_points.push_row({std::min(a, b), std::max(a, b)});
      if (nb < 0) {
        out.ridge_vertices.push_back(-1);
        out.ridge_vertices.push_back(s);
      } else {
        out.ridge_vertices.push_back(s);
        out.ridge_vertices.push_back(nb);
      }
      out.ridge_offsets.push_back(static_cast<index_t>(out.ridge_vertices.size()));
    }
}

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

/// 3-D ridges: for each vertex a and each neighbour b > a, the tetrahedra
/// around edge ab in cyclic order (from one hull side to the other, after a
/// -1, for hull edges). Parallel over vertices in spatial order; concatenated
/// in that order.
void ridges_3(const Triangulation& t, const Incidence& inc, PowerDiagram& out) {
  const std::vector<index_t> order = vertex_order(t);
  const auto n = static_cast<index_t>(order.size());
  const int workers = worker_count(n, 1 << 14);
  std::vector<Ridges> parts(static_cast<std::size_t>(workers));
  parallel_for(n, workers, [&](int w, index_t begin, index_t end) {
    Ridges& r = parts[w];
    Star star(t, inc);
    std::vector<index_t> seen;
    for (index_t k_a = begin; k_a < end; ++k_a) {
      const index_t a = order[k_a];
      star.load(a);
      seen.clear();
      for (index_t s = 0; s < star.size(); ++s)
        for (int i = 0; i < 4; ++i) {
          const index_t b = star.vertex(s, i);
          if (b <= a || std::find(seen.begin(), seen.end(), b) != seen.end()) continue;
          seen.push_back(b);
          const std::size_t first = r.vertices.size();
          r.sizes.push_back(star.ring(s, b, r.vertices));
          for (std::size_t k = first; k < r.vertices.size(); ++k)
            if (r.vertices[k] >= 0) r.vertices[k] = star.cell(r.vertices[k]);
          r.points.push_back(a);
          r.points.push_back(b);
        }
    }
  });
  Ridges all;
  for (const auto& p : parts) all.append(p);
  out.ridge_points.rows = static_cast<index_t>(all.points.size() / 2);
  out.ridge_points.data = std::move(all.points);
  out.ridge_vertices = std::move(all.vertices);
  out.ridge_offsets.resize(all.sizes.size() + 1);
  out.ridge_offsets[0] = 0;
  for (std::size_t i = 0; i < all.sizes.size(); ++i)
    out.ridge_offsets[i + 1] = out.ridge_offsets[i] + all.sizes[i];
}

// ---------------------------------------------------------------------------------
// Clipping: a cell is the bounds cut by the half-spaces of its neighbours.

/// Volume (area) and centroid of a polytope.
std::pair<double, V3> mass(const Poly& p) {
  if (p.empty) return {0.0, V3{NAN, NAN, NAN}};
  double total = 0;
  V3 moment{0, 0, 0};
  if (p.dim == 2) {
    const int k = p.loop_offsets[1];
    const V3& o = p.v[p.loop[0]];
    for (int i = 1; i + 1 < k; ++i) {
      const V3 a = sub(p.v[p.loop[i]], o), b = sub(p.v[p.loop[i + 1]], o);
      const double area = 0.5 * (a[0] * b[1] - a[1] * b[0]);
      total += area;
      moment = add(moment, scale(add(a, b), area / 3));
    }
    if (total <= 0) return {0.0, V3{NAN, NAN, NAN}};
    return {total, add(o, scale(moment, 1 / total))};
  }
  const V3& o = p.v[p.loop[0]];
  for (std::size_t f = 0; f < p.tags.size(); ++f) {
    const int first = p.loop_offsets[f], k = p.loop_offsets[f + 1] - first;
    const V3 a = sub(p.v[p.loop[first]], o);
    for (int i = 1; i + 1 < k; ++i) {
      const V3 b = sub(p.v[p.loop[first + i]], o), c = sub(p.v[p.loop[first + i + 1]], o);
      const double vol = dot(a, cross(b, c)) / 6;
      total += vol;
      moment = add(moment, scale(add(add(a, b), c), vol / 4));
    }
  }
  if (total <= 0) return {0.0, V3{NAN, NAN, NAN}};
  return {total, add(o, scale(moment, 1 / total))};
}

struct CellParts {
  std::vector<double> vertices;
  std::vector<index_t> vertex_counts, face_sizes, face_vertices, face_neighbors, face_counts;
};

void clip_cells(const Triangulation& t, const Incidence& inc, const PointsView& points,
                const double* weights, const VoronoiOptions& options, PowerDiagram& out) {
  const int dim = t.dim;
  const index_t n = t.n_points;
  V3 lo{0, 0, 0}, hi{0, 0, 0};
  for (int c = 0; c < dim; ++c) {
    lo[c] = options.lo[c];
    hi[c] = options.hi[c];
  }
  const double size = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
  // The bounds: the box cut by the extra half-spaces, once.
  Poly bounds = box_poly(dim, lo, hi);
  Clipper clipper;
  const std::size_t k = static_cast<std::size_t>(dim + 1);
  for (std::size_t h = 0; h + k <= options.halfspaces.size(); h += k) {
    Plane plane{{0, 0, 0}, options.halfspaces[h + dim], -1};
    for (int c = 0; c < dim; ++c) plane.n[c] = options.halfspaces[h + c];
    const double norm = std::sqrt(dot(plane.n, plane.n));
    clipper.clip(bounds, plane, 1e-14 * (norm * size + std::abs(plane.c)));
  }
  ClippedCells& cells = out.cells;
  cells.volumes.assign(static_cast<std::size_t>(n), 0.0);
  cells.centroids.assign(static_cast<std::size_t>(n * dim), NAN);
  const int workers = worker_count(n, 256);
  std::vector<CellParts> parts(static_cast<std::size_t>(workers));
  parallel_for(n, workers, [&](int w, index_t begin, index_t end) {
    CellParts& part = parts[w];
    Clipper clip;
    Poly poly;
    std::vector<std::pair<double, index_t>> neighbours;
    std::vector<int> used;
    Star star(t, inc);
    std::vector<index_t> seen, ring;
    // Every vertex of the cell of v (a bounded cell: the circumcentres of its
    // star) inside the box and the half-spaces: the cell is, being convex.
    const auto inside_bounds = [&](index_t v) {
      for (index_t j = inc.offsets[v]; j < inc.offsets[v + 1]; ++j) {
        const double* x = out.vertices.data() + 3 * inc.simplices[j];
        for (int c = 0; c < 3; ++c)
          if (!(x[c] >= lo[c] && x[c] <= hi[c])) return false;
        for (std::size_t h = 0; h + 4 <= options.halfspaces.size(); h += 4) {
          const double* a = options.halfspaces.data() + h;
          if (!(a[0] * x[0] + a[1] * x[1] + a[2] * x[2] <= a[3])) return false;
        }
      }
      return true;
    };
    for (index_t v = begin; v < end; ++v) {
      const bool has_cell = inc.offsets[v + 1] > inc.offsets[v] && !bounds.empty;
      if (has_cell) {
        V3 pv{0, 0, 0};  // the clipping works relative to the point
        if (dim == 3 && !out.cell_unbounded[v] && inside_bounds(v)) {
          // The whole cell lies inside: its faces are its ridges, no clipping.
          poly.clear();
          poly.dim = 3;
          star.load(v);
          for (index_t j = 0; j < star.size(); ++j) {
            const double* x = out.vertices.data() + 3 * star.cell(j);
            poly.v.push_back({x[0], x[1], x[2]});
          }
          seen.clear();
          for (index_t j = 0; j < star.size(); ++j)
            for (int i = 0; i < 4; ++i) {
              const index_t b = star.vertex(j, i);
              if (b == v || std::find(seen.begin(), seen.end(), b) != seen.end()) continue;
              seen.push_back(b);
              ring.clear();
              star.ring(j, b, ring);
              for (index_t x : ring) poly.loop.push_back(static_cast<int>(x));
              poly.loop_offsets.push_back(static_cast<int>(poly.loop.size()));
              poly.tags.push_back(b);
            }
        } else {
          pv = row3(points, v);
          const double wv = weights ? weights[v] : 0.0;
          neighbours.clear();
          for (index_t j = inc.offsets[v]; j < inc.offsets[v + 1]; ++j) {
            const index_t* s = t.simplices.data() + (dim + 1) * inc.simplices[j];
            for (int i = 0; i <= dim; ++i)
              if (s[i] != v) {
                const V3 d = sub(row3(points, s[i]), pv);
                neighbours.push_back({dot(d, d), s[i]});
              }
          }
          std::sort(neighbours.begin(), neighbours.end());
          neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
          // Work relative to the point: planes 2 d . y <= |d|^2 - (w_u - w_v).
          poly = bounds;
          for (auto& x : poly.v) x = sub(x, pv);
          // r2: squared radius of a ball about the point that holds the polytope.
          // A plane n . y <= c with c >= |n| r misses it: skipped, and for
          // Voronoi cells (neighbours by distance) so are all that follow.
          const auto radius2 = [&] {
            double r = 0;
            for (int x : poly.loop) r = std::max(r, dot(poly.v[x], poly.v[x]));
            return r;
          };
          double r2 = radius2();
          for (const auto& nb : neighbours) {
            const double c = nb.first - (weights ? weights[nb.second] - wv : 0.0);
            if (c > 0 && c * c >= 4 * nb.first * r2 * (1 + 1e-12)) {
              if (weights) continue;
              break;
            }
            const V3 d = sub(row3(points, nb.second), pv);
            const Plane plane{scale(d, 2), c, nb.second};
            if (clip.clip(poly, plane, 1e-14 * (2 * std::sqrt(nb.first) * size + std::abs(c)))) {
              if (poly.empty) break;
              r2 = radius2();
            }
          }
        }
        for (auto& x : poly.v) x = add(x, pv);
        const auto [volume, centroid] = mass(poly);
        if (volume > 0) {
          cells.volumes[v] = volume;
          for (int c = 0; c < dim; ++c) cells.centroids[dim * v + c] = centroid[c];
        } else {
          poly.empty = true;
        }
      }
      if (!has_cell || poly.empty) {
        part.vertex_counts.push_back(0);
        part.face_counts.push_back(0);
        continue;
      }
      // Compact the used vertices into this worker's buffer.
      const index_t base = static_cast<index_t>(part.vertices.size()) / dim;
      used.assign(poly.v.size(), -1);
      index_t count = 0;
      for (int x : poly.loop)
        if (used[x] < 0) {
          used[x] = static_cast<int>(count++);
          for (int c = 0; c < dim; ++c) part.vertices.push_back(poly.v[x][c]);
        }
      part.vertex_counts.push_back(count);
      if (dim == 2) {
        const int kk = poly.loop_offsets[1];
        for (int e = 0; e < kk; ++e) {
          part.face_vertices.push_back(base + used[poly.loop[e]]);
          part.face_vertices.push_back(base + used[poly.loop[(e + 1) % kk]]);
          part.face_sizes.push_back(2);
          part.face_neighbors.push_back(poly.tags[e]);
        }
        part.face_counts.push_back(kk);
      } else {
        for (std::size_t f = 0; f < poly.tags.size(); ++f) {
          for (int j = poly.loop_offsets[f]; j < poly.loop_offsets[f + 1]; ++j)
            part.face_vertices.push_back(base + used[poly.loop[j]]);
          part.face_sizes.push_back(poly.loop_offsets[f + 1] - poly.loop_offsets[f]);
          part.face_neighbors.push_back(poly.tags[f]);
        }
        part.face_counts.push_back(static_cast<index_t>(poly.tags.size()));
      }
    }
  });
  // Concatenate the workers' parts (in cell order: the result does not depend
  // on the worker count).
  cells.vertex_offsets.assign(1, 0);
  cells.cell_face_offsets.assign(1, 0);
  cells.face_offsets.assign(1, 0);
  for (const auto& part : parts) {
    const index_t base = static_cast<index_t>(cells.vertices.size()) / dim;
    cells.vertices.insert(cells.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (index_t c : part.vertex_counts) cells.vertex_offsets.push_back(cells.vertex_offsets.back() + c);
    for (index_t c : part.face_counts)
      cells.cell_face_offsets.push_back(cells.cell_face_offsets.back() + c);
    for (index_t s : part.face_sizes) cells.face_offsets.push_back(cells.face_offsets.back() + s);
    for (index_t x : part.face_vertices) cells.face_vertices.push_back(base + x);
    cells.face_neighbors.insert(cells.face_neighbors.end(), part.face_neighbors.begin(),
                                part.face_neighbors.end());
  }
}

}  // namespace

void check_bounds(const VoronoiOptions& options, int dim) {
  if (!options.clip) {
    if (!options.halfspaces.empty())
      throw InvalidInput("halfspaces need bounds: give the box that contains the polytope");
    return;
  }
  for (int c = 0; c < dim; ++c)
    if (!std::isfinite(options.lo[c]) || !std::isfinite(options.hi[c]) ||
        !(options.lo[c] < options.hi[c])) {
      std::ostringstream s;
      s << "bounds must be finite with lo < hi in every coordinate; coordinate " << c << " has lo = "
        << options.lo[c] << ", hi = " << options.hi[c];
      throw InvalidInput(s.str());
    }
  if (options.halfspaces.size() % static_cast<std::size_t>(dim + 1) != 0)
    throw InvalidInput("halfspaces must have " + std::to_string(dim + 1) + " columns");
  for (std::size_t i = 0; i < options.halfspaces.size(); ++i)
    if (!std::isfinite(options.halfspaces[i]))
      throw InvalidInput("halfspaces[" + std::to_string(i / (dim + 1)) + "] is not finite");
  for (std::size_t i = 0; i < options.halfspaces.size(); i += dim + 1) {
    double norm = 0;
    for (int c = 0; c < dim; ++c) norm += options.halfspaces[i + c] * options.halfspaces[i + c];
    if (norm == 0)
      throw InvalidInput("halfspaces[" + std::to_string(i / (dim + 1)) + "] has a zero normal");
  }
}

PowerDiagram dual_diagram(Triangulation&& t, const PointsView& points, const double* weights,
                          const VoronoiOptions& options) {
  PowerDiagram out;
  out.vertices = circumcentres(t, points, weights);
  Incidence inc = incidence(t);
  out.cell_unbounded.assign(static_cast<std::size_t>(t.n_points), 0);
  for (index_t v : t.hull_facets) out.cell_unbounded[v] = 1;
  if (t.dim == 2) {
    ridges_2(t, out);
    out.cell_vertices = inc.simplices;
    order_cells_2(t, inc, out.cell_vertices);
  } else {
    ridges_3(t, inc, out);
  }
  if (options.clip) {
    out.clipped = true;
    clip_cells(t, inc, points, weights, options, out);
  }
  out.cell_offsets = std::move(inc.offsets);
  if (t.dim == 3) out.cell_vertices = std::move(inc.simplices);
  out.triangulation = std::move(t);
  return out;
}

}  // namespace shapequery::detail
