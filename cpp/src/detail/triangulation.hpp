// CGAL triangulations with the input index as vertex info, built from a
// PointsView and copied out into a shapequery::Triangulation. Shared by the
// Delaunay and regular triangulations (and the queries built on them).
// Include only from the few translation units that instantiate CGAL
// triangulations: they compile slowly.
#pragma once

#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/Spatial_lock_grid_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <numeric>
#include <type_traits>
#include <string>
#include <vector>

#include "detail/cancel.hpp"
#include "detail/kernel.hpp"
#include "detail/parallel.hpp"
#include "detail/vertex_groups.hpp"
#include "shapequery/delaunay.hpp"
#include "shapequery/error.hpp"
#include "shapequery/points.hpp"

namespace shapequery::detail {

// Kernel (detail/kernel.hpp): the triangulations construct nothing, so
// their combinatorics are exact.

#ifdef CGAL_LINKED_WITH_TBB
using ParallelTag = CGAL::Parallel_tag;
constexpr bool have_parallel_triangulation = true;
#else
using ParallelTag = CGAL::Sequential_tag;
constexpr bool have_parallel_triangulation = false;
#endif

/// (point, input index) pairs for CGAL's range insertion, made on the fly.
template <class Point, int Dim>
struct MakeInput {
  const double* data = nullptr;
  const double* weights = nullptr;
  std::pair<Point, index_t> operator()(index_t i) const {
    const double* p = data + static_cast<std::size_t>(i) * Dim;
    if constexpr (Dim == 2) {
      if constexpr (std::is_same_v<Point, Kernel::Weighted_point_2>)
        return {Point(Kernel::Point_2(p[0], p[1]), weights[i]), i};
      else
        return {Point(p[0], p[1]), i};
    } else {
      if constexpr (std::is_same_v<Point, Kernel::Weighted_point_3>)
        return {Point(Kernel::Point_3(p[0], p[1], p[2]), weights[i]), i};
      else
        return {Point(p[0], p[1], p[2]), i};
    }
  }
};

/// The k-th point of `order`, for CGAL's range insertion.
template <class Point, int Dim>
struct SortedInput {
  MakeInput<Point, Dim> make;
  const std::size_t* order = nullptr;
  std::pair<Point, index_t> operator()(index_t k) const {
    return make(static_cast<index_t>(order[k]));
  }
};

/// Points per insertion batch: between batches the insertion polls the
/// cancellation flag, so a batch must take well under 0.5 s even on a loaded
/// machine (2^14 points took 0.3 s on one core at a load of 15). Parallel
/// insertion slows down far more under load (2^15 points on two threads: 1.6
/// to 4 s), so its batches are smaller. CGAL sorts each batch spatially again:
/// sequential Delaunay of 10^6 random points took 7.6 CPU s with and without
/// the batches.
constexpr index_t insertion_batch = index_t{1} << 14;
constexpr index_t parallel_insertion_batch = index_t{1} << 12;

/// Points per spatial sort before the insertion: the sort of 3 * 10^6 points
/// at once took 2.5 to 4.5 s on a loaded machine, with no poll. Each chunk's
/// order starts over the whole space, and its insertions wander further: with
/// 2^17-point chunks sequential Delaunay of 10^6 points took 1.5 times the CPU
/// time of one sort, with 2^19 1.2 times; with 2^20 it is one sort (7.3 CPU s,
/// as without batches), and a chunk's sort still ends well within a second.
constexpr index_t sort_chunk = index_t{1} << 20;

/// Inserts all points into `tr` (CGAL's spatially sorted range insertion, a
/// batch at a time); throws Cancelled between batches when asked to. The
/// points are sorted (a chunk at a time), and the batches are consecutive in
/// that order: each is then a compact region, and its insertions stay in cache
/// (batches in input order scattered each over the whole triangulation: 1.7
/// times the CPU time on 300,000 random points).
/// For parallel insertion the same holds less certainly: threads inserting
/// into one compact batch meet on more locks (not measured on a quiet machine).
template <class Tr, int Dim>
void insert_points(Tr& tr, const PointsView& points, const double* weights,
                   index_t batch = insertion_batch) {
  using Point = typename Tr::Point;
  const MakeInput<Point, Dim> make{points.data, weights};
  std::vector<std::size_t> order(static_cast<std::size_t>(points.n));  // the sort's key type
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (points.n > batch) {
    using Bare = std::conditional_t<Dim == 2, Kernel::Point_2, Kernel::Point_3>;
    std::vector<Bare> bare(static_cast<std::size_t>(points.n));
    const MakeInput<Bare, Dim> make_bare{points.data, nullptr};
    for (index_t i = 0; i < points.n; ++i) bare[i] = make_bare(i).first;
    using Pmap = typename CGAL::Pointer_property_map<Bare>::type;
    using Traits = std::conditional_t<Dim == 2, CGAL::Spatial_sort_traits_adapter_2<Kernel, Pmap>,
                                      CGAL::Spatial_sort_traits_adapter_3<Kernel, Pmap>>;
    const Traits traits(CGAL::make_property_map(bare));
    for (index_t begin = 0; begin < points.n; begin += sort_chunk) {
      check_cancelled();
      const auto end = static_cast<std::size_t>(std::min(points.n, begin + sort_chunk));
      CGAL::spatial_sort(order.begin() + begin, order.begin() + end, traits);
    }
  }
  const SortedInput<Point, Dim> input{make, order.data()};
  auto first = boost::make_transform_iterator(boost::counting_iterator<index_t>(0), input);
  for (index_t begin = 0; begin < points.n; begin += batch) {
    check_cancelled();
    tr.insert(first + begin, first + std::min(points.n, begin + batch));
  }
  check_cancelled();
}

/// Builds a 3-D triangulation sequentially or, when Tr is concurrent, with
/// `threads` TBB workers; then hands it to fn(tr) while it is alive.
template <class SequentialTr, class ParallelTr, class Fn>
auto with_triangulation_3(const PointsView& points, const double* weights, int threads, Fn&& fn) {
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 1) {
    typename ParallelTr::Lock_data_structure locks(bounding_box(points), 50);
    ParallelTr tr(&locks);
    tbb::task_arena arena(threads);
    arena.execute(
        [&] { insert_points<ParallelTr, 3>(tr, points, weights, parallel_insertion_batch); });
    return fn(tr);
  }
#else
  (void)threads;
#endif
  SequentialTr tr;
  insert_points<SequentialTr, 3>(tr, points, weights);
  return fn(tr);
}

/// The vertex map: input index of every finite vertex's info, merged duplicates
/// resolved to their smallest index (vertex infos relabelled to it).
template <class Tr, class VertexRange>
std::vector<index_t> map_vertices(Tr&, VertexRange vertices, const PointsView& points,
                                  const double* weights, index_t n_vertices) {
  std::vector<index_t> map(static_cast<std::size_t>(points.n), -1);
  for (auto v : vertices) map[v->info()] = v->info();
  if (n_vertices < points.n) {
    resolve_vertex_groups(points, weights, map);
    for (auto v : vertices) v->info() = map[v->info()];
  }
  return map;
}

/// Copies a 3-D triangulation out: cells numbered in iteration order.
template <class Tr>
Triangulation extract_3(Tr& tr, const PointsView& points, const double* weights) {
  if (tr.dimension() < 3)
    fail_dimension(points, tr.dimension(), static_cast<index_t>(tr.number_of_vertices()),
                   weights != nullptr);
  Triangulation out;
  out.dim = 3;
  out.n_points = points.n;
  out.n_vertices = static_cast<index_t>(tr.number_of_vertices());
  out.vertex_map = map_vertices(tr, tr.finite_vertex_handles(), points, weights, out.n_vertices);
  // Cell handles first (one walk of the container; number_of_finite_cells()
  // would be another), then numbers and vertices, then neighbours, both on
  // all cores.
  std::vector<typename Tr::Cell_handle> cells;
  cells.reserve(tr.tds().number_of_cells());  // all cells, infinite ones too: O(1)
  for (auto c : tr.finite_cell_handles()) cells.push_back(c);
  const auto n_cells = static_cast<index_t>(cells.size());
  out.simplices.resize(static_cast<std::size_t>(4 * n_cells));
  out.neighbors.resize(static_cast<std::size_t>(4 * n_cells));
  std::vector<typename Tr::Cell_handle> hull;
  tr.incident_cells(tr.infinite_vertex(), std::back_inserter(hull));
  for (auto c : hull) c->info() = -1;
  const int workers = worker_count(n_cells);
  parallel_for(n_cells, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      index_t* s = out.simplices.data() + 4 * k;
      for (int i = 0; i < 4; ++i) s[i] = c->vertex(i)->info();
      c->info() = k;
    }
  });
  parallel_for(n_cells, workers, [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      index_t* s = out.neighbors.data() + 4 * k;
      for (int i = 0; i < 4; ++i) s[i] = c->neighbor(i)->info();
    }
  });
  // Facet opposite the infinite vertex i of an (positively oriented) infinite
  // cell: (i+1, i+2, i+3) faces outward for odd i; swap two for even i.
  out.hull_facets.resize(3 * hull.size());
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const auto c = hull[h];
    const int i = c->index(tr.infinite_vertex());
    int a = (i + 1) & 3, b = (i + 2) & 3, d = (i + 3) & 3;
    if (i % 2 == 0) std::swap(b, d);
    out.hull_facets[3 * h] = c->vertex(a)->info();
    out.hull_facets[3 * h + 1] = c->vertex(b)->info();
    out.hull_facets[3 * h + 2] = c->vertex(d)->info();
  }
  return out;
}

/// Copies a 2-D triangulation out.
template <class Tr>
Triangulation extract_2(Tr& tr, const PointsView& points, const double* weights) {
  if (tr.dimension() < 2)
    fail_dimension(points, tr.dimension(), static_cast<index_t>(tr.number_of_vertices()),
                   weights != nullptr);
  Triangulation out;
  out.dim = 2;
  out.n_points = points.n;
  out.n_vertices = static_cast<index_t>(tr.number_of_vertices());
  out.vertex_map = map_vertices(tr, tr.finite_vertex_handles(), points, weights, out.n_vertices);
  const auto n_faces = static_cast<std::size_t>(tr.number_of_faces());
  out.simplices.resize(3 * n_faces);
  out.neighbors.resize(3 * n_faces);
  std::vector<typename Tr::Face_handle> hull;
  {
    auto f = tr.incident_faces(tr.infinite_vertex()), done = f;
    if (f != nullptr) do {
        hull.push_back(f);
      } while (++f != done);
  }
  for (auto f : hull) f->info() = -1;
  index_t k = 0;
  for (auto f : tr.finite_face_handles()) {
    index_t* s = out.simplices.data() + 3 * k;
    for (int i = 0; i < 3; ++i) s[i] = f->vertex(i)->info();
    f->info() = k++;
  }
  k = 0;
  for (auto f : tr.finite_face_handles()) {
    index_t* s = out.neighbors.data() + 3 * k++;
    for (int i = 0; i < 3; ++i) s[i] = f->neighbor(i)->info();
  }
  // Infinite face (inf, a, b) counter-clockwise: the hull runs b -> a counter-clockwise.
  out.hull_facets.resize(2 * hull.size());
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const auto f = hull[h];
    const int i = f->index(tr.infinite_vertex());
    out.hull_facets[2 * h] = f->vertex((i + 2) % 3)->info();
    out.hull_facets[2 * h + 1] = f->vertex((i + 1) % 3)->info();
  }
  return out;
}

}  // namespace shapequery::detail
