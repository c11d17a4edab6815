#include "shapequery/poles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "detail/delaunay_triangulation.hpp"
#include "detail/parallel.hpp"
#include "detail/vertex_groups.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

namespace {

using K = detail::Kernel;

void write_row(std::ostringstream& s, const PointsView& p, index_t i) {
  const double* r = p.row(i);
  s << '(' << r[0] << ", " << r[1] << ", " << r[2] << ')';
}

[[noreturn]] void fail_rank(const PointsView& samples, int rank) {
  std::ostringstream s;
  s << "points: poles need samples that span space; the " << samples.n << " samples span "
    << std::max(rank, 0) << " dimension" << (rank == 1 ? "" : "s");
  if (rank == 2) s << " (coplanar)";
  if (rank == 1) s << " (collinear)";
  if (rank <= 0) s << " (all equal)";
  throw DegenerateInput(s.str());
}

/// Names one pair of equal samples (the smallest index that is not a vertex,
/// and the vertex at its place).
template <class Tr>
[[noreturn]] void fail_duplicate(Tr& tr, const PointsView& samples) {
  std::vector<char> seen(static_cast<std::size_t>(samples.n), 0);
  for (auto v : tr.finite_vertex_handles()) seen[v->info()] = 1;
  index_t i = 0;
  while (i < samples.n && seen[i]) ++i;
  const double* p = samples.row(i);
  const index_t j = tr.nearest_vertex(typename Tr::Point(p[0], p[1], p[2]))->info();
  std::ostringstream s;
  s << "points[" << std::min(i, j) << "] and points[" << std::max(i, j) << "] are equal: ";
  write_row(s, samples, i);
  s << "; poles need distinct samples";
  throw InvalidInput(s.str());
}

/// The poles from a triangulation holding the samples (vertex info = index).
template <class Tr>
Poles poles_of(Tr& tr, const PointsView& samples, double box_scale) {
  const index_t n = samples.n;
  if (tr.dimension() < 3) fail_rank(samples, tr.dimension());
  if (static_cast<index_t>(tr.number_of_vertices()) < n) fail_duplicate(tr, samples);

  // The enclosing cube: its corners are vertices n .. n + 7.
  const CGAL::Bbox_3 box = detail::bounding_box(samples);
  const double mid[3] = {(box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2,
                         (box.zmin() + box.zmax()) / 2};
  const double diagonal =
      std::sqrt((box.xmax() - box.xmin()) * (box.xmax() - box.xmin()) +
                (box.ymax() - box.ymin()) * (box.ymax() - box.ymin()) +
                (box.zmax() - box.zmin()) * (box.zmax() - box.zmin()));
  const double half = box_scale * diagonal;
  typename Tr::Cell_handle hint;
  for (int k = 0; k < 8; ++k) {
    const typename Tr::Point corner(mid[0] + ((k & 1) ? half : -half),
                                    mid[1] + ((k & 2) ? half : -half),
                                    mid[2] + ((k & 4) ? half : -half));
    auto v = tr.insert(corner, hint);
    v->info() = n + k;
    hint = v->cell();
  }

  // Every cell incident to a sample is finite now. One pass computes each
  // circumcentre (a Voronoi vertex) once; the cell's info becomes its number.
  std::vector<typename Tr::Cell_handle> cells;
  cells.reserve(tr.tds().number_of_cells());
  for (auto c : tr.finite_cell_handles()) cells.push_back(c);
  const auto m = static_cast<index_t>(cells.size());
  std::vector<double> center(static_cast<std::size_t>(3 * m)), radius(static_cast<std::size_t>(m));
  std::vector<std::uint8_t> boxed(static_cast<std::size_t>(m));
  detail::parallel_for(m, detail::worker_count(m), [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      // Vertices in index order: the rounded centre does not depend on how the
      // cell happens to list them (nor, then, on the thread count).
      typename Tr::Vertex_handle v[4] = {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
      std::sort(v, v + 4, [](auto a, auto b) { return a->info() < b->info(); });
      const auto& p0 = v[0]->point();
      const auto cc = CGAL::circumcenter(p0, v[1]->point(), v[2]->point(), v[3]->point());
      center[3 * k] = cc.x();
      center[3 * k + 1] = cc.y();
      center[3 * k + 2] = cc.z();
      radius[k] = std::sqrt(CGAL::squared_distance(cc, p0));
      boxed[k] = v[3]->info() >= n;
      c->info() = k;
    }
  });

  // First pole: the incident cell of largest circumradius (the distance from
  // a sample to the circumcentres of its cells).
  std::vector<index_t> first(static_cast<std::size_t>(n), -1), second(static_cast<std::size_t>(n), -1);
  for (index_t k = 0; k < m; ++k) {
    const auto c = cells[k];
    for (int i = 0; i < 4; ++i) {
      const index_t s = c->vertex(i)->info();
      if (s < n && (first[s] < 0 || radius[k] > radius[first[s]])) first[s] = k;
    }
  }
  // Second pole: the largest on the other side of the sample from the first.
  index_t missing = 0;
  for (index_t k = 0; k < m; ++k) {
    const auto c = cells[k];
    const double* v = center.data() + 3 * k;
    for (int i = 0; i < 4; ++i) {
      const index_t s = c->vertex(i)->info();
      if (s >= n || (second[s] >= 0 && radius[k] <= radius[second[s]])) continue;
      const double* x = samples.row(s);
      const double* p1 = center.data() + 3 * first[s];
      const double dot = (v[0] - x[0]) * (p1[0] - x[0]) + (v[1] - x[1]) * (p1[1] - x[1]) +
                         (v[2] - x[2]) * (p1[2] - x[2]);
      if (dot < 0) second[s] = k;
    }
  }
  std::vector<char> lacking(static_cast<std::size_t>(n), 0);
  for (index_t s = 0; s < n; ++s) {
    lacking[s] = second[s] < 0;
    missing += lacking[s];
  }
  if (missing > 0) {
    // Rounded circumcentres can leave a sample with no Voronoi vertex strictly
    // on the far side (exactly, there always is one: the sample is inside its
    // bounded cell): take the vertex of smallest cosine to the first pole.
    std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    for (index_t k = 0; k < m; ++k) {
      const auto c = cells[k];
      const double* v = center.data() + 3 * k;
      for (int i = 0; i < 4; ++i) {
        const index_t s = c->vertex(i)->info();
        if (s >= n || !lacking[s] || k == first[s]) continue;
        const double* x = samples.row(s);
        const double* p1 = center.data() + 3 * first[s];
        const double d[3] = {v[0] - x[0], v[1] - x[1], v[2] - x[2]};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double cosine =
            len > 0 ? (d[0] * (p1[0] - x[0]) + d[1] * (p1[1] - x[1]) + d[2] * (p1[2] - x[2])) / len
                    : 0.0;
        if (cosine < best[s]) {
          second[s] = k;
          best[s] = cosine;
        }
      }
    }
    for (index_t s = 0; s < n; ++s)
      if (second[s] < 0) second[s] = first[s];  // a cell of one Voronoi vertex: impossible
  }

  // Keep the Voronoi vertices that are poles, in cell order.
  std::vector<index_t> number(static_cast<std::size_t>(m), -1);
  for (index_t s = 0; s < n; ++s) number[first[s]] = number[second[s]] = 0;
  index_t count = 0;
  for (index_t k = 0; k < m; ++k)
    if (number[k] == 0) number[k] = count++;
  Poles out;
  out.n_samples = n;
  out.centers.resize(static_cast<std::size_t>(3 * count));
  out.radii.resize(static_cast<std::size_t>(count));
  out.from_box.resize(static_cast<std::size_t>(count));
  for (index_t k = 0; k < m; ++k) {
    const index_t j = number[k];
    if (j < 0) continue;
    for (int c = 0; c < 3; ++c) out.centers[3 * j + c] = center[3 * k + c];
    out.radii[j] = radius[k];
    out.from_box[j] = boxed[k];
  }
  out.sample_poles.resize(static_cast<std::size_t>(2 * n));
  for (index_t s = 0; s < n; ++s) {
    out.sample_poles[2 * s] = number[first[s]];
    out.sample_poles[2 * s + 1] = number[second[s]];
  }
  return out;
}

}  // namespace

Poles poles(const PointsView& samples, const PolesOptions& options) {
  check_points(samples, "points", 5);
  if (samples.dim != 3)
    throw InvalidInput("points must have 3 columns, got " + std::to_string(samples.dim));
  if (!(options.box_scale >= 1) || !std::isfinite(options.box_scale)) {
    std::ostringstream s;
    s << "box_scale must be a finite number >= 1, got " << options.box_scale;
    throw InvalidInput(s.str());
  }
  const int threads = detail::triangulation_threads(samples.n, options.threads);
  return detail::with_triangulation_3<detail::Delaunay3, detail::Delaunay3Parallel>(
      samples, nullptr, threads,
      [&](auto& tr) { return poles_of(tr, samples, options.box_scale); });
}

}  // namespace shapequery
