#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/power_diagram.hpp"
#include "shapequery/regular_triangulation.hpp"
#include "shapequery/voronoi.hpp"

using namespace shapequery;

namespace {
std::vector<double> random_points(index_t n, int dim, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> p(static_cast<std::size_t>(n * dim));
  for (auto& x : p) x = u(g);
  return p;
}
}  // namespace

TEST_CASE("voronoi: clipped cells fill the box, vertices equidistant") {
  for (int dim : {2, 3}) {
    const auto p = random_points(300, dim, 5);
    VoronoiOptions o;
    o.clip = true;
    o.lo = {0, 0, 0};
    o.hi = {1, 1, 1};
    const PowerDiagram v = voronoi(points_view(p.data(), 300, dim), o);
    const double total = std::accumulate(v.cells.volumes.begin(), v.cells.volumes.end(), 0.0);
    CHECK(total == Approx(1.0).epsilon(1e-12));
    CHECK(v.cell_offsets.size() == 301);
    // every cell vertex is equidistant from the simplex's points
    const Triangulation& t = v.triangulation;
    for (index_t s = 0; s < t.n_simplices(); s += 17) {
      double d0 = 0;
      for (int i = 0; i <= dim; ++i) {
        double d = 0;
        for (int c = 0; c < dim; ++c) {
          const double x = v.vertices[dim * s + c] - p[dim * t.simplices[(dim + 1) * s + i] + c];
          d += x * x;
        }
        if (i == 0) d0 = d;
        CHECK(d == Approx(d0).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("power_diagram: equal weights give voronoi; hidden points have empty cells") {
  const auto p = random_points(200, 3, 6);
  const auto view = points_view(p.data(), 200, 3);
  const std::vector<double> w(200, 0.25);
  VoronoiOptions o;
  o.clip = true;
  o.hi = {1, 1, 1};
  const PowerDiagram a = voronoi(view, o), b = power_diagram(view, weights_view(w.data(), 200), o);
  CHECK(a.triangulation.simplices == b.triangulation.simplices);
  CHECK(a.ridge_points == b.ridge_points);
  for (std::size_t i = 0; i < a.cells.volumes.size(); ++i)
    CHECK(a.cells.volumes[i] == Approx(b.cells.volumes[i]).margin(1e-15));
  std::vector<double> q = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0, 4, 0.5, 0.5, 0.5};
  const std::vector<double> wq = {9, 9, 9, 9, 0.01};
  const Triangulation rt = regular_triangulation(points_view(q.data(), 5, 3), weights_view(wq.data(), 5));
  CHECK(rt.vertex_map[4] == -1);
  const std::vector<double> nan_weights = {0, 0, NAN, 0, 0};
  CHECK_THROWS_WITH(regular_triangulation(points_view(q.data(), 5, 3),
                                          weights_view(nan_weights.data(), 5)),
                    Catch::Contains("weights[2]"));
  CHECK_THROWS_WITH(regular_triangulation(points_view(q.data(), 5, 3), weights_view(wq.data(), 4)),
                    Catch::Contains("weights must have shape (5,): one entry per point, got 4"));
  o.lo = {0, 0, 2};
  CHECK_THROWS_AS(voronoi(view, o), InvalidInput);
}
