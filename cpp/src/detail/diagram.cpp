#include "detail/diagram.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "detail/clip_cells.hpp"
#include "detail/convex_clip.hpp"
#include "detail/parallel.hpp"
#include "detail/power_vertex.hpp"
#include "detail/vertex_star.hpp"
#include "shapequery/error.hpp"

namespace shapequery::detail {

namespace {

/// The incidence of `t`'s vertices: its simplices grouped by vertex.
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
    const CancelPoll cancel;
    for (index_t k_a = begin; k_a < end; ++k_a) {
      cancel.every(k_a - begin);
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
