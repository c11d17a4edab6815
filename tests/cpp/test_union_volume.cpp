#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/union_volume.hpp"

using namespace shapequery;

namespace {
const double pi = 3.14159265358979323846;
double ball(double r) { return 4.0 / 3.0 * pi * r * r * r; }
}  // namespace

TEST_CASE("union_volume: two unit balls at distance 1", "[union_volume]") {
  const std::vector<double> c{0, 0, 0, 1, 0, 0};
  const std::vector<double> r{1, 1};
  const UnionVolume u = union_volume(balls_view(c.data(), r.data(), 2));
  CHECK(u.volume == Approx(27 * pi / 12).epsilon(1e-13));
  CHECK(u.standard_error == 0);
}

TEST_CASE("union_volume: exact agrees with Monte Carlo on random balls", "[union_volume]") {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  const index_t n = 80;
  std::vector<double> c(3 * n), r(n);
  for (auto& x : c) x = u(g);
  for (auto& x : r) x = 0.05 + 0.2 * u(g);
  const auto view = balls_view(c.data(), r.data(), n);
  const UnionVolume exact = union_volume(view);
  UnionVolumeOptions mc;
  mc.method = UnionVolumeMethod::monte_carlo;
  mc.samples = 200000;
  const UnionVolume est = union_volume(view, mc);
  CHECK(std::abs(exact.volume - est.volume) < 4.5 * est.standard_error);
  double sum = 0;
  for (index_t i = 0; i < n; ++i) {
    CHECK(exact.ball_volumes[i] <= ball(r[i]) * (1 + 1e-12));
    sum += exact.ball_volumes[i];
  }
  CHECK(sum == Approx(exact.volume).epsilon(1e-13));
}

TEST_CASE("union_volume: disjoint balls sum, bad radii throw", "[union_volume]") {
  const std::vector<double> c{0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10};
  std::vector<double> r{1, 2, 0.5, 1.5};
  const auto view = balls_view(c.data(), r.data(), 4);
  CHECK(union_volume(view).volume ==
        Approx(ball(1) + ball(2) + ball(0.5) + ball(1.5)).epsilon(1e-13));
  r[2] = -1;
  CHECK_THROWS_AS(union_volume(view), InvalidInput);
  r[2] = NAN;
  CHECK_THROWS_AS(union_volume(view), InvalidInput);
}

TEST_CASE("union_volume: cube-corner balls, planes through one point", "[union_volume]") {
  // Unit balls at (+-0.3)^3: every piece is a ball cut by an octant, all equal;
  // the total is 8 times the piece: 11.9837775918985 by adaptive quadrature
  // (scipy, test_cube_corner_balls_against_quadrature).
  std::vector<double> c;
  for (int i = 0; i < 8; ++i)
    c.insert(c.end(), {(i >> 2) ? 0.3 : -0.3, ((i >> 1) & 1) ? 0.3 : -0.3, (i & 1) ? 0.3 : -0.3});
  const std::vector<double> r(8, 1.0);
  const UnionVolume u = union_volume(balls_view(c.data(), r.data(), 8));
  for (int i = 1; i < 8; ++i) CHECK(u.ball_volumes[i] == Approx(u.ball_volumes[0]).epsilon(1e-12));
  CHECK(u.volume == Approx(11.983777591898535).epsilon(1e-10));
}
