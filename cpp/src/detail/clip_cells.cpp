#include "detail/clip_cells.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "detail/convex_clip.hpp"
#include "detail/parallel.hpp"
#include "detail/vertex_star.hpp"

namespace shapequery::detail {

namespace {

/// Volume (area) and centroid of a polytope.
std::pair<double, V3> volume_and_centroid(const Poly& p) {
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

}  // namespace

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
    const CancelPoll cancel;
    for (index_t v = begin; v < end; ++v) {
      cancel.every<64>(v - begin);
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
        const auto [volume, centroid] = volume_and_centroid(poly);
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

}  // namespace shapequery::detail
