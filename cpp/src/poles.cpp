#include "shapequery/poles.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "detail/delaunay_triangulation.hpp"
#include "detail/parallel.hpp"
#include "detail/power_vertex.hpp"
#include "detail/vertex_groups.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

namespace {

using K = detail::Kernel;

/// The affine dimension of the samples (0 to 3), by exact predicates: the
/// triangulation starts from the box corners, so it cannot tell.
int affine_rank(const PointsView& s) {
  const auto pt = [&](index_t i) { return K::Point_3(s.row(i)[0], s.row(i)[1], s.row(i)[2]); };
  const K::Point_3 a = pt(0);
  index_t i = 1;
  while (i < s.n && pt(i) == a) ++i;
  if (i == s.n) return 0;
  const K::Point_3 b = pt(i);
  while (i < s.n && CGAL::collinear(a, b, pt(i))) ++i;
  if (i == s.n) return 1;
  const K::Point_3 c = pt(i);
  while (i < s.n && CGAL::coplanar(a, b, c, pt(i))) ++i;
  return i == s.n ? 2 : 3;
}

[[noreturn]] void fail_rank(const PointsView& samples, int rank) {
  std::ostringstream s;
  s << "points: poles need samples that span space; the " << samples.n << " samples span "
    << rank << " dimension" << (rank == 1 ? "" : "s");
  if (rank == 2) s << " (coplanar)";
  if (rank == 1) s << " (collinear)";
  if (rank == 0) s << " (all equal)";
  throw DegenerateInput(s.str());
}

/// Names one pair of equal samples (the smallest index that is not a vertex,
/// and the vertex at its place).
template <class Tr>
[[noreturn]] void fail_duplicate(Tr& tr, const PointsView& samples) {
  std::vector<char> seen(static_cast<std::size_t>(samples.n), 0);
  for (auto v : tr.finite_vertex_handles())
    if (v->info() < samples.n) seen[v->info()] = 1;
  index_t i = 0;
  while (i < samples.n && seen[i]) ++i;
  const double* p = samples.row(i);
  const index_t j = tr.nearest_vertex(typename Tr::Point(p[0], p[1], p[2]))->info();
  std::ostringstream s;
  s << "points[" << std::min(i, j) << "] and points[" << std::max(i, j)
    << "] are equal: (" << p[0] << ", " << p[1] << ", " << p[2]
    << "); poles need distinct samples";
  throw InvalidInput(s.str());
}

/// The 8 corners of the enclosing cube (see PolesOptions::box_scale).
std::vector<K::Point_3> box_corners(const PointsView& samples, double box_scale) {
  const CGAL::Bbox_3 box = detail::bounding_box(samples);
  const double mid[3] = {(box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2,
                         (box.zmin() + box.zmax()) / 2};
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(),
               dz = box.zmax() - box.zmin();
  const double half = box_scale * std::sqrt(dx * dx + dy * dy + dz * dz);
  std::vector<K::Point_3> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(mid[0] + ((k & 1) ? half : -half), mid[1] + ((k & 2) ? half : -half),
                         mid[2] + ((k & 4) ? half : -half));
  return corners;
}

/// Inserts the corners as vertices n .. n + 7.
template <class Tr>
void insert_corners(Tr& tr, const PointsView& samples, const std::vector<K::Point_3>& corners) {
  typename Tr::Cell_handle hint;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    auto v = tr.insert(corners[k], hint);
    v->info() = samples.n + static_cast<index_t>(k);
    hint = v->cell();
  }
}

/// Raises `slot` to `value` (non-negative doubles order as their bit patterns).
inline void raise_to(std::atomic<std::uint64_t>& slot, std::uint64_t value) {
  std::uint64_t current = slot.load(std::memory_order_relaxed);
  while (value > current &&
         !slot.compare_exchange_weak(current, value, std::memory_order_relaxed)) {
  }
}

inline void lower_to(std::atomic<index_t>& slot, index_t value) {
  index_t current = slot.load(std::memory_order_relaxed);
  while (value < current &&
         !slot.compare_exchange_weak(current, value, std::memory_order_relaxed)) {
  }
}

inline std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// The poles from the triangulation of the samples and the box corners.
template <class Tr>
Poles poles_of(Tr& tr, const PointsView& samples) {
  const index_t n = samples.n;
  if (static_cast<index_t>(tr.number_of_vertices()) < n + 8) fail_duplicate(tr, samples);
  // Samples renumbered in the container's order (the spatially sorted
  // insertion order): the per-sample arrays below are then read in nearly the
  // order the cells are, not at random. input[r] is sample r's input index.
  std::vector<index_t> input(static_cast<std::size_t>(n));
  std::vector<double> x(static_cast<std::size_t>(3 * n));
  {
    index_t r = 0;
    for (auto v : tr.finite_vertex_handles()) {
      if (v->info() >= n) continue;  // a box corner keeps its number
      input[r] = v->info();
      const auto& p = v->point();
      x[3 * r] = p.x();
      x[3 * r + 1] = p.y();
      x[3 * r + 2] = p.z();
      v->info() = r++;
    }
  }

  // Every cell incident to a sample is finite. The cells are numbered (cell
  // info) and walked in parallel slices; the per-sample maxima are atomic,
  // ties broken towards the smaller cell number. Pass 1 computes every
  // circumcentre once and the largest circumradius around each sample (its
  // distance to its farthest Voronoi vertex).
  std::vector<typename Tr::Cell_handle> cells;
  cells.reserve(tr.tds().number_of_cells());
  for (auto c : tr.finite_cell_handles()) cells.push_back(c);
  const auto m = static_cast<index_t>(cells.size());
  const int workers = detail::worker_count(m);
  std::vector<double> center(static_cast<std::size_t>(3 * m)), radius(static_cast<std::size_t>(m));
  std::vector<std::atomic<std::uint64_t>> best(static_cast<std::size_t>(n));
  std::vector<std::atomic<index_t>> pole(static_cast<std::size_t>(n));
  for (auto& b : best) b.store(0, std::memory_order_relaxed);
  for (auto& p : pole) p.store(m, std::memory_order_relaxed);
  std::vector<index_t> first(static_cast<std::size_t>(n));
  detail::check_cancelled();
  detail::parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      // Vertices in index order: the rounded centre does not depend on how the
      // cell happens to list them (nor, then, on the thread count).
      typename Tr::Vertex_handle v[4] = {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
      const auto key = [&](typename Tr::Vertex_handle h) {
        return h->info() < n ? input[h->info()] : h->info();
      };
      std::sort(v, v + 4, [&](auto a, auto b) { return key(a) < key(b); });
      double xyz[4][3];
      const double* corners[4];
      for (int i = 0; i < 4; ++i) {
        const auto& q = v[i]->point();
        xyz[i][0] = q.x();
        xyz[i][1] = q.y();
        xyz[i][2] = q.z();
        corners[i] = xyz[i];
      }
      double* cc = center.data() + 3 * k;
      detail::power_vertex(corners, nullptr, cc);
      radius[k] = std::sqrt((cc[0] - xyz[0][0]) * (cc[0] - xyz[0][0]) +
                            (cc[1] - xyz[0][1]) * (cc[1] - xyz[0][1]) +
                            (cc[2] - xyz[0][2]) * (cc[2] - xyz[0][2]));
      c->info() = k;
      if (!std::isfinite(radius[k])) continue;  // a nearly flat cell, rounded to infinity
      const std::uint64_t r = bits(radius[k]);
      for (int i = 0; i < 4 && v[i]->info() < n; ++i) raise_to(best[v[i]->info()], r);
    }
  });
  // Pass 2: the first pole is the (first) cell of that radius.
  detail::check_cancelled();
  detail::parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      const std::uint64_t r = bits(radius[k]);
      for (int i = 0; i < 4; ++i) {
        const index_t s = c->vertex(i)->info();
        if (s < n && best[s].load(std::memory_order_relaxed) == r) lower_to(pole[s], k);
      }
    }
  });
  for (index_t s = 0; s < n; ++s) {
    first[s] = pole[s].load(std::memory_order_relaxed);
    if (first[s] == m)
      throw Error("poles: every Voronoi vertex of points[" + std::to_string(input[s]) +
                  "] rounds to infinity");
    best[s].store(0, std::memory_order_relaxed);
    pole[s].store(m, std::memory_order_relaxed);
  }
  // Passes 3 and 4: the same for the second pole, among the Voronoi vertices
  // v of the sample s with (v - s).(p1 - s) < 0.
  std::vector<double> axis(static_cast<std::size_t>(3 * n));  // p1 - s
  for (index_t s = 0; s < n; ++s)
    for (int c = 0; c < 3; ++c) axis[3 * s + c] = center[3 * first[s] + c] - x[3 * s + c];
  const auto far_side = [&](index_t s, index_t k) {
    const double* q = x.data() + 3 * s;
    const double* v = center.data() + 3 * k;
    const double* a = axis.data() + 3 * s;
    return (v[0] - q[0]) * a[0] + (v[1] - q[1]) * a[1] + (v[2] - q[2]) * a[2] < 0;
  };
  detail::check_cancelled();
  detail::parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      const std::uint64_t r = bits(radius[k]);
      for (int i = 0; i < 4; ++i) {
        const index_t s = c->vertex(i)->info();
        if (s < n && r > best[s].load(std::memory_order_relaxed) && std::isfinite(radius[k]) &&
            far_side(s, k))
          raise_to(best[s], r);
      }
    }
  });
  detail::check_cancelled();
  detail::parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      const std::uint64_t r = bits(radius[k]);
      for (int i = 0; i < 4; ++i) {
        const index_t s = c->vertex(i)->info();
        if (s < n && best[s].load(std::memory_order_relaxed) == r && far_side(s, k))
          lower_to(pole[s], k);
      }
    }
  });
  std::vector<index_t> second(static_cast<std::size_t>(n));
  index_t missing = 0;
  for (index_t s = 0; s < n; ++s) {
    second[s] = pole[s].load(std::memory_order_relaxed);
    missing += second[s] == m;
  }
  if (missing > 0) {
    // Rounded circumcentres can leave a sample with no Voronoi vertex strictly
    // on the far side (exactly, there always is one: the sample is inside its
    // bounded cell): take the vertex of smallest cosine to the first pole.
    std::vector<double> cosine(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<char> lacking(static_cast<std::size_t>(n));
    for (index_t s = 0; s < n; ++s) lacking[s] = second[s] == m;
    for (index_t k = 0; k < m; ++k) {
      const auto c = cells[k];
      const double* v = center.data() + 3 * k;
      for (int i = 0; i < 4; ++i) {
        const index_t s = c->vertex(i)->info();
        if (s >= n || !lacking[s] || k == first[s]) continue;
        const double* q = x.data() + 3 * s;
        const double* a = axis.data() + 3 * s;
        const double d[3] = {v[0] - q[0], v[1] - q[1], v[2] - q[2]};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double cos = len > 0 ? (d[0] * a[0] + d[1] * a[1] + d[2] * a[2]) / len : 0.0;
        if (cos < cosine[s]) {
          cosine[s] = cos;
          second[s] = k;
        }
      }
    }
    for (index_t s = 0; s < n; ++s)
      if (second[s] == m) second[s] = first[s];  // a cell of one Voronoi vertex: impossible
  }

  // Keep the Voronoi vertices that are poles, in cell order.
  std::vector<index_t> number(static_cast<std::size_t>(m), -1);
  for (index_t s = 0; s < n; ++s) number[first[s]] = number[second[s]] = 0;
  index_t count = 0;
  for (index_t k = 0; k < m; ++k)
    if (number[k] == 0) number[k] = count++;
  Poles out;
  out.n_samples = n;
  out.centers = Matrix<double, 3>(count);
  out.radii.resize(static_cast<std::size_t>(count));
  out.from_box.resize(static_cast<std::size_t>(count));
  for (index_t k = 0; k < m; ++k) {
    const index_t j = number[k];
    if (j < 0) continue;
    for (int c = 0; c < 3; ++c) out.centers(j, c) = center[3 * k + c];
    out.radii[j] = radius[k];
    const auto c = cells[k];
    bool boxed = false;
    for (int i = 0; i < 4; ++i) boxed = boxed || c->vertex(i)->info() >= n;
    out.from_box[j] = boxed;
  }
  out.sample_poles = Matrix<index_t, 2>(n);
  for (index_t s = 0; s < n; ++s) {
    out.sample_poles(input[s], 0) = number[first[s]];
    out.sample_poles(input[s], 1) = number[second[s]];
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
  const int rank = affine_rank(samples);
  if (rank < 3) fail_rank(samples, rank);
  const auto corners = box_corners(samples, options.box_scale);
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 1) {
    // The samples first, in parallel, then the corners: with the corners in
    // first, every insertion near the hull would lock the lock grid's corner
    // cells (where the corners clamp to) and the threads would mostly wait.
    detail::Delaunay3Parallel::Lock_data_structure locks(detail::bounding_box(samples), 50);
    detail::Delaunay3Parallel tr(&locks);
    tbb::task_arena arena(threads);
    arena.execute([&] {
      detail::insert_points_3(tr, samples, nullptr);
    });
    insert_corners(tr, samples, corners);
    return poles_of(tr, samples);
  }
#endif
  // Sequentially the corners first: they are the hull from the start, so no
  // sample is outside it, and no corner has to see the whole hull (and every
  // flat cell's huge circumsphere) of the samples.
  detail::Delaunay3 tr;
  insert_corners(tr, samples, corners);
  detail::insert_points_3(tr, samples, nullptr);
  return poles_of(tr, samples);
}

}  // namespace shapequery
