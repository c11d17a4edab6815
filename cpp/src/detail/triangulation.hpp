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
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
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

/// Points per insertion batch of the 2-D triangulations: between batches the
/// insertion polls the cancellation flag, so a batch must take well under
/// 0.5 s even on a loaded machine (2^14 points took 0.3 s on one core at a
/// load of 15).
constexpr index_t insertion_batch = index_t{1} << 14;

/// Points per cancellation poll of the 3-D insertion loops (sequential, and per
/// parallel task): a few milliseconds of insertion.
constexpr index_t insertion_poll = index_t{1} << 10;

/// Points per spatial sort before the insertion: the sort of 3 * 10^6 points
/// at once took 2.5 to 4.5 s on a loaded machine, with no poll. Each chunk's
/// order starts over the whole space, and its insertions wander further: with
/// 2^17-point chunks sequential Delaunay of 10^6 points took 1.5 times the CPU
/// time of one sort, with 2^19 1.2 times; with 2^20 it is one sort (7.3 CPU s,
/// as without batches), and a chunk's sort still ends well within a second.
constexpr index_t sort_chunk = index_t{1} << 20;

/// The input indices in spatial order (CGAL's BRIO + Hilbert sort, a chunk at
/// a time, polling between chunks; none up to `batch` points, which CGAL's
/// range insertion sorts itself); in parallel when Tag is CGAL::Parallel_tag.
template <class Tag, int Dim>
std::vector<std::size_t> spatial_order(const PointsView& points, index_t batch) {
  std::vector<std::size_t> order(static_cast<std::size_t>(points.n));  // the sort's key type
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (points.n <= batch) return order;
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
    CGAL::spatial_sort<Tag>(order.begin() + begin, order.begin() + end, traits);
  }
  return order;
}

/// The rounds of CGAL's 3-D multiscale (BRIO) sort of order[begin, end), as
/// ascending bounds, coarsest round first: CGAL sorts the first eighth of a
/// range of 64 or more points on its own (recursively) before the rest.
inline std::vector<std::size_t> brio_rounds(std::size_t begin, std::size_t end) {
  std::vector<std::size_t> cuts{end};
  for (std::size_t hi = end; hi - begin >= 64;) {
    hi = begin + static_cast<std::size_t>(static_cast<double>(hi - begin) * 0.125);
    cuts.push_back(hi);
  }
  cuts.push_back(begin);
  std::reverse(cuts.begin(), cuts.end());
  return cuts;
}

/// Inserts the 2-D points into `tr` (CGAL's spatially sorted range insertion,
/// a batch at a time, consecutive in one spatial order so that each batch is a
/// compact region); throws Cancelled between batches when asked to.
template <class Tr, int Dim>
void insert_points(Tr& tr, const PointsView& points, const double* weights) {
  static_assert(Dim == 2, "3-D triangulations: with_triangulation_3 / insert_points_3");
  using Point = typename Tr::Point;
  const std::vector<std::size_t> order =
      spatial_order<CGAL::Sequential_tag, 2>(points, insertion_batch);
  const SortedInput<Point, Dim> input{MakeInput<Point, Dim>{points.data, weights}, order.data()};
  auto first = boost::make_transform_iterator(boost::counting_iterator<index_t>(0), input);
  for (index_t begin = 0; begin < points.n; begin += insertion_batch) {
    check_cancelled();
    tr.insert(first + begin, first + std::min(points.n, begin + insertion_batch));
  }
  check_cancelled();
}

/// Inserts point `i` with `hint` as the walk's start, as CGAL's range insertion
/// does (the vertex info set to i, also on a duplicate: the vertex map resolves
/// it); returns the next hint. A hidden weighted point makes no vertex.
template <class Tr>
typename Tr::Cell_handle insert_one(Tr& tr, const typename Tr::Point& p, index_t i,
                                    typename Tr::Cell_handle hint) {
  if constexpr (std::is_same_v<typename Tr::Point, Kernel::Weighted_point_3>) {
    typename Tr::Locate_type lt;
    int li, lj;
    const auto c = tr.locate(p, lt, li, lj, hint);
    const auto v = tr.insert(p, lt, c, li, lj);
    if (v == typename Tr::Vertex_handle()) return c;
    v->info() = i;
    return v->cell();
  } else {
    const auto v = tr.insert(p, hint);
    v->info() = i;
    return v->cell();
  }
}

#ifdef CGAL_LINKED_WITH_TBB
/// CGAL's own functor of its parallel range insertion (a protected member).
template <class Tr>
struct ParallelInsertion : Tr {
  using Functor = typename Tr::template Insert_point_with_info<Tr>;
};
#endif

/// Inserts all 3-D points into `tr` in one spatial order, one point at a time,
/// as CGAL's range insertion does after its sort, but without CGAL's copies of
/// the input and with a cancellation poll every insertion_poll points (a
/// range insertion per batch sorted each batch again, and its parallel form
/// started, joined and inserted 100 points sequentially per batch: 1.2 to 1.4
/// times raw CGAL's time). When Tr is concurrent, in the calling thread's TBB
/// arena, with CGAL's locking insertion functor; throws Cancelled when asked to.
template <class Tr>
void insert_points_3(Tr& tr, const PointsView& points, const double* weights) {
  using Point = typename Tr::Point;
  constexpr bool parallel = !std::is_same_v<typename Tr::Concurrency_tag, CGAL::Sequential_tag>;
  using SortTag = std::conditional_t<parallel, CGAL::Parallel_tag, CGAL::Sequential_tag>;
  const std::vector<std::size_t> order = spatial_order<SortTag, 3>(points, 0);
  const MakeInput<Point, 3> make{points.data, weights};
  const CancelPoll cancel;
  typename Tr::Cell_handle hint;
  index_t k = 0;
  if constexpr (!parallel) {
    for (; k < points.n; ++k) {
      cancel.every<insertion_poll>(k);
      const auto i = static_cast<index_t>(order[k]);
      hint = insert_one(tr, make(i).first, i, hint);
    }
  } else {
#ifdef CGAL_LINKED_WITH_TBB
    std::vector<Point> input(static_cast<std::size_t>(points.n));
    for (index_t i = 0; i < points.n; ++i) input[i] = make(i).first;
    std::vector<index_t> infos(static_cast<std::size_t>(points.n));
    std::iota(infos.begin(), infos.end(), index_t{0});
    // The first points alone (until the triangulation is 3-D), as CGAL does.
    for (; k < points.n && (k < 100 || tr.dimension() < 3); ++k) {
      const auto i = static_cast<index_t>(order[k]);
      hint = insert_one(tr, input[i], i, hint);
    }
    if (k < points.n) {
      int finite = 0;  // the hint cell may be infinite: start from a finite vertex of it
      while (tr.is_infinite(hint->vertex(finite))) ++finite;
      tbb::enumerable_thread_specific<typename Tr::Vertex_handle> hints(hint->vertex(finite));
      const typename ParallelInsertion<Tr>::Functor insert(tr, input, infos, order, hints);
      // One parallel loop per BRIO round, coarsest first: a round is one
      // Hilbert curve over the space, at the density of the rounds before it,
      // so the threads' parts of it are apart. (One loop over the whole order
      // gave one thread the fine points of a region that the other had not
      // made dense yet: the power crust of 2 * 10^4 samples took 3 times as
      // long on 2 threads.)
      for (index_t chunk = 0; chunk < points.n; chunk += sort_chunk) {
        const auto end = std::min(points.n, chunk + sort_chunk);
        const auto cuts =
            brio_rounds(static_cast<std::size_t>(chunk), static_cast<std::size_t>(end));
        for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
          const std::size_t begin = std::max(cuts[r], static_cast<std::size_t>(k));
          if (begin >= cuts[r + 1]) continue;
          tbb::parallel_for(
              tbb::blocked_range<std::size_t>(begin, cuts[r + 1],
                                              static_cast<std::size_t>(insertion_poll)),
              [&](const tbb::blocked_range<std::size_t>& range) {
                cancel.poll();  // before the functor takes any lock
                insert(range);
              },
              tbb::simple_partitioner());
        }
      }
    }
#endif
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
    arena.execute([&] { insert_points_3(tr, points, weights); });
    return fn(tr);
  }
#else
  (void)threads;
#endif
  SequentialTr tr;
  insert_points_3(tr, points, weights);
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
  // Cells numbered in the container's order while their handles are
  // collected (one walk of the container: number_of_finite_cells() would be
  // another), hull cells -1; then vertices and neighbours in one pass on all
  // cores.
  std::vector<typename Tr::Cell_handle> cells;
  cells.reserve(tr.tds().number_of_cells());  // all cells, infinite ones too: O(1)
  for (auto c : tr.finite_cell_handles()) {
    c->info() = static_cast<index_t>(cells.size());
    cells.push_back(c);
  }
  const auto n_cells = static_cast<index_t>(cells.size());
  out.simplices.resize(static_cast<std::size_t>(4 * n_cells));
  out.neighbors.resize(static_cast<std::size_t>(4 * n_cells));
  std::vector<typename Tr::Cell_handle> hull;
  tr.incident_cells(tr.infinite_vertex(), std::back_inserter(hull));
  for (auto c : hull) c->info() = -1;
  parallel_for(n_cells, worker_count(n_cells), [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const auto c = cells[k];
      index_t* s = out.simplices.data() + 4 * k;
      index_t* nb = out.neighbors.data() + 4 * k;
      for (int i = 0; i < 4; ++i) {
        s[i] = c->vertex(i)->info();
        nb[i] = c->neighbor(i)->info();
      }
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
