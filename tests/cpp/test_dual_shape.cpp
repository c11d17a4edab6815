#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "shapequery/dual_shape.hpp"
#include "shapequery/error.hpp"

using namespace shapequery;

TEST_CASE("dual_shape: four overlapping balls give a solid tetrahedron", "[dual_shape]") {
  const double s = 1.5 / std::sqrt(8.0);
  const std::vector<double> c{s, s, s, s, -s, -s, -s, s, -s, -s, -s, s};
  const std::vector<double> r{1, 1, 1, 1};
  const SimplicialComplex k = dual_shape(balls_view(c.data(), r.data(), 4));
  CHECK(k.n_vertices() == 4);
  CHECK(k.n_edges() == 6);
  CHECK(k.n_triangles() == 4);
  CHECK(k.n_tetrahedra() == 1);
  CHECK(k.euler_characteristic() == 1);
}

TEST_CASE("dual_shape: a ring of balls has Euler characteristic 0", "[dual_shape]") {
  const int n = 12;
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<double> c, r(n, 1.0);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / n;
    c.insert(c.end(), {3 * std::cos(t), 3 * std::sin(t), u(g)});
  }
  CHECK(dual_shape(balls_view(c.data(), r.data(), n)).euler_characteristic() == 0);
}

TEST_CASE("dual_shape: coplanar centres are degenerate", "[dual_shape]") {
  const std::vector<double> c{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::vector<double> r{1, 1, 1, 1};
  CHECK_THROWS_AS(dual_shape(balls_view(c.data(), r.data(), 4)), DegenerateInput);
}

TEST_CASE("dual_shape: a finite radius whose square overflows is refused, not sent to GMP",
          "[dual_shape]") {
  // 1e155 squared is inf: as a power weight it reached GMP's exact fallback (SIGFPE)
  const double s = 1.5 / std::sqrt(8.0);
  const std::vector<double> c{s, s, s, s, -s, -s, -s, s, -s, -s, -s, s};
  const std::vector<double> r{1, 1, 1e155, 1};
  CHECK_THROWS_AS(dual_shape(balls_view(c.data(), r.data(), 4)), InvalidInput);
  CHECK_THROWS_WITH(dual_shape(balls_view(c.data(), r.data(), 4)),
                    Catch::StartsWith("radii[2] must be finite and >= 0, got 1e+155; its square "
                                      "is a power weight"));
}
