#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/minimal_enclosing_ball.hpp"

using namespace shapequery;

TEST_CASE("minimal_enclosing_ball on the set a miniball gets wrong") {
  const std::vector<double> p{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, -2, 0};
  const Ball b = minimal_enclosing_ball(points_view(p.data(), 5));
  CHECK(b.radius == Approx(1.5).epsilon(1e-15));
  CHECK(b.center[1] == Approx(-0.5).epsilon(1e-15));
  CHECK(std::abs(b.center[0]) < 1e-15);
  CHECK(b.support == std::vector<index_t>{1, 4});
}

TEST_CASE("minimal_enclosing_ball streams large clouds: every point inside") {
  std::mt19937 gen(3);
  std::normal_distribution<double> g;
  std::vector<double> p(3 * 100000);
  for (auto& x : p) x = g(gen);
  const Ball b = minimal_enclosing_ball(points_view(p.data(), 100000));
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); i += 3) {
    const double d = std::hypot(p[i] - b.center[0], p[i + 1] - b.center[1], p[i + 2] - b.center[2]);
    worst = std::max(worst, d);
  }
  CHECK(worst <= b.radius * (1 + 1e-12));
  CHECK(b.support.size() >= 2);
}

TEST_CASE("minimal_enclosing_ball of balls") {
  const std::vector<double> c{0, 0, 0, 4, 0, 0};
  const std::vector<double> r{1, 2};
  const Ball b = minimal_enclosing_ball(balls_view(c.data(), r.data(), 2));
  CHECK(b.radius == Approx(3.5));
  CHECK(b.center[0] == Approx(2.5));
  const std::vector<double> bad{1, -1};
  CHECK_THROWS_WITH(minimal_enclosing_ball(balls_view(c.data(), bad.data(), 2)),
                    Catch::Contains("radii[1]"));
  // A C++ caller's radii of another length are named, not read past their end.
  const BallsView short_radii{points_view(c.data(), 2), {r.data(), 1}};
  CHECK_THROWS_WITH(minimal_enclosing_ball(short_radii),
                    Catch::Contains("radii must have shape (2,): one entry per center, got 1"));
}
