// Cancellation (shapequery/cancel.hpp): a raised flag stops the long queries
// with Cancelled, on every worker thread; a lowered one changes nothing.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <random>
#include <thread>
#include <vector>

#include "detail/parallel.hpp"
#include "shapequery/cancel.hpp"
#include "shapequery/delaunay.hpp"
#include "shapequery/regular_triangulation.hpp"
#include "shapequery/union_volume.hpp"

using namespace shapequery;

namespace {
std::vector<double> random_points(index_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p(static_cast<std::size_t>(3 * n));
  for (double& x : p) x = u(rng);
  return p;
}
}  // namespace

TEST_CASE("a raised flag stops delaunay and union_volume with Cancelled") {
  const std::vector<double> p = random_points(100000, 1);
  const PointsView view = points_view(p.data(), 100000);
  const std::atomic<bool> stop{true};
  {
    const CancelScope scope(stop);
    CHECK_THROWS_AS(delaunay(view), Cancelled);
    const std::vector<double> radii(100000, 0.01);
    CHECK_THROWS_AS(union_volume(BallsView{view, {radii.data(), 100000}},
                                 {UnionVolumeMethod::monte_carlo, 1000000}),
                    Cancelled);
  }
  // the scope is over: the same call runs, and gives the triangulation of a lowered flag
  const Triangulation free = delaunay(view, {1});
  const std::atomic<bool> go{false};
  const CancelScope scope(go);
  CHECK(delaunay(view, {1}).n_simplices() == free.n_simplices());
}

namespace {
/// Seconds from raising the flag (300 ms into `run`) to `run` throwing Cancelled.
template <class Run>
double cancel_latency(Run&& run) {
  std::atomic<bool> stop{false};
  std::chrono::steady_clock::time_point raised;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    raised = std::chrono::steady_clock::now();
    stop = true;
  });
  const CancelScope scope(stop);
  CHECK_THROWS_AS(run(), Cancelled);
  const auto latency = std::chrono::steady_clock::now() - raised;
  raiser.join();
  return std::chrono::duration<double>(latency).count();
}
}  // namespace

TEST_CASE("a flag raised during delaunay stops it within a fraction of a second") {
  const index_t n = 2000000;  // about 10 s of insertion on one core
  const std::vector<double> p = random_points(n, 2);
  CHECK(cancel_latency([&] { return delaunay(points_view(p.data(), n), {1}); }) < 1.0);
}

TEST_CASE("a flag raised during a parallel triangulation stops it within a fraction of a second") {
  // The parallel insertion polls in every task of insertion_poll points, on
  // TBB's workers (which have no flag of their own); the parallel sort before
  // it between chunks of 2^20 points. Latencies of 1.4 and 1.7 s were
  // measured at a load of 25 on 2 cores.
  const index_t n = 2000000;
  const std::vector<double> p = random_points(n, 3);
  const std::vector<double> w(static_cast<std::size_t>(n), 0.0);
  const PointsView points = points_view(p.data(), n);
  CHECK(cancel_latency([&] { return delaunay(points, {2}); }) < 3.0);
  CHECK(cancel_latency([&] {
          return regular_triangulation(points, weights_view(w.data(), n), {2});
        }) < 3.0);
}

TEST_CASE("parallel_for hands the caller's flag to every worker and rethrows Cancelled") {
  const std::atomic<bool> stop{true};
  const CancelScope scope(stop);
  std::atomic<int> saw{0};
  CHECK_THROWS_AS(detail::parallel_for(4, 4,
                                       [&](int, index_t, index_t) {
                                         if (detail::cancel_flag() == &stop) ++saw;
                                         detail::check_cancelled();
                                       }),
                  Cancelled);
  CHECK(saw == 4);
}
