#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/union_distance.hpp"

using namespace shapequery;

TEST_CASE("union_distance: two unit balls, outside and on the crease axis", "[union_distance]") {
  const std::vector<double> c{0, 0, 0, 1, 0, 0};
  const std::vector<double> r{1, 1};
  const std::vector<double> x{3, 0, 0, 0.5, 0, 0, -0.5, 0, 0};
  const auto d = union_distance(balls_view(c.data(), r.data(), 2), points_view(x.data(), 3));
  REQUIRE(d.size() == 3);
  CHECK(d[0] == Approx(1.0).margin(1e-14));
  CHECK(d[1] == Approx(-std::sqrt(0.75)).margin(1e-14));
  CHECK(d[2] == Approx(-0.5).margin(1e-14));
}

TEST_CASE("union_distance: at the centres of two unit balls on a skew axis", "[union_distance]") {
  // From either centre every boundary point is 1 away; from the midpoint the crease
  // circle is sqrt(1 - d^2 / 4) away. On the circle's axis its nearest point is any.
  const std::vector<double> c{0, 0, 0, 0.8, 0.3, 0.1};
  const std::vector<double> r{1, 1};
  const double d2 = 0.8 * 0.8 + 0.3 * 0.3 + 0.1 * 0.1;
  const std::vector<double> x{0, 0, 0, 0.8, 0.3, 0.1, 0.4, 0.15, 0.05};
  const auto d = union_distance(balls_view(c.data(), r.data(), 2), points_view(x.data(), 3));
  REQUIRE(d.size() == 3);
  CHECK(d[0] == Approx(-1.0).margin(1e-14));
  CHECK(d[1] == Approx(-1.0).margin(1e-14));
  CHECK(d[2] == Approx(-std::sqrt(1 - d2 / 4)).margin(1e-14));
}

TEST_CASE("union_boundary_distance: one ball about its centre", "[union_distance]") {
  const std::vector<double> c{0, 0, 0};
  const std::vector<double> r{2};
  UnionBoundaryDistanceOptions o;
  o.per_ball = 20;
  const auto u =
      union_boundary_distance(balls_view(c.data(), r.data(), 1), points_view(c.data(), 1), o);
  CHECK(u.points.rows == 20);
  CHECK(u.max == Approx(2.0));
  CHECK(u.mean == Approx(2.0));
  o.per_ball = 0;
  CHECK_THROWS_AS(
      union_boundary_distance(balls_view(c.data(), r.data(), 1), points_view(c.data(), 1), o),
      InvalidInput);
}
