// Raw CGAL 3-D triangulations of points read from a binary file (n x 3
// float64, then n float64 weights for "regular"), as CGAL's own examples
// build them: range insertion of (point, index) pairs. Prints one JSON line:
// the build time, and the time to copy the cells out as int64 vertex indices
// (what any binding must do at least once).
//
//   cgal_raw delaunay|regular FILE N THREADS
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "../raw_input.hpp"

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Clock = std::chrono::steady_clock;

template <class Concurrency>
using DT = CGAL::Delaunay_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<
           CGAL::Triangulation_vertex_base_with_info_3<std::int64_t, K>,
           CGAL::Delaunay_triangulation_cell_base_3<K>, Concurrency>>;

template <class Concurrency>
using RT = CGAL::Regular_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<
           CGAL::Triangulation_vertex_base_with_info_3<std::int64_t, K,
                                                       CGAL::Regular_triangulation_vertex_base_3<K>>,
           CGAL::Regular_triangulation_cell_base_3<K, CGAL::Triangulation_cell_base_3<K>,
                                                   CGAL::Discard_hidden_points>,
           Concurrency>>;

static double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

template <class Tr>
static void report(Tr& tr, Clock::time_point t0) {
  const auto t1 = Clock::now();
  std::vector<std::int64_t> cells;
  cells.reserve(4 * tr.number_of_finite_cells());
  for (auto c : tr.finite_cell_handles())
    for (int i = 0; i < 4; ++i) cells.push_back(c->vertex(i)->info());
  const auto t2 = Clock::now();
  std::printf("{\"build\": %.6f, \"copy_out\": %.6f, \"vertices\": %zu, \"cells\": %zu}\n",
              seconds(t0, t1), seconds(t1, t2), static_cast<std::size_t>(tr.number_of_vertices()),
              cells.size() / 4);
}

template <class Tr, class Input>
static void run_sequential(const std::vector<Input>& input) {
  const auto t0 = Clock::now();
  Tr tr(input.begin(), input.end());
  report(tr, t0);
}

template <class Tr, class Input>
static void run_parallel(const std::vector<Input>& input, int threads, const CGAL::Bbox_3& box) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    const auto t0 = Clock::now();
    typename Tr::Lock_data_structure locks(box, 50);
    Tr tr(input.begin(), input.end(), &locks);
    report(tr, t0);
  });
}

int main(int argc, char** argv) {
  RawInput input;
  if (const int status = read_raw_input(argc, argv, "cgal_raw", input)) return status;
  const long n = input.n;
  const int threads = input.threads;
  const bool weighted = input.weighted;
  const std::vector<double>& data = input.data;
  double lo[3] = {data[0], data[1], data[2]}, hi[3] = {data[0], data[1], data[2]};
  for (long i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], data[3 * i + c]);
      hi[c] = std::max(hi[c], data[3 * i + c]);
    }
  const CGAL::Bbox_3 box(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  if (!weighted) {
    std::vector<std::pair<K::Point_3, std::int64_t>> input;
    input.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i)
      input.emplace_back(K::Point_3(data[3 * i], data[3 * i + 1], data[3 * i + 2]), i);
    if (threads > 1) run_parallel<DT<CGAL::Parallel_tag>>(input, threads, box);
    else run_sequential<DT<CGAL::Sequential_tag>>(input);
  } else {
    std::vector<std::pair<K::Weighted_point_3, std::int64_t>> input;
    input.reserve(static_cast<std::size_t>(n));
    const double* w = data.data() + 3 * n;
    for (long i = 0; i < n; ++i)
      input.emplace_back(
          K::Weighted_point_3(K::Point_3(data[3 * i], data[3 * i + 1], data[3 * i + 2]), w[i]), i);
    if (threads > 1) run_parallel<RT<CGAL::Parallel_tag>>(input, threads, box);
    else run_sequential<RT<CGAL::Sequential_tag>>(input);
  }
  return 0;
}
