#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/points.hpp"

using namespace shapequery;

TEST_CASE("check_points accepts finite 2-D and 3-D points") {
  const std::vector<double> xyz{0, 0, 0, 1, 2, 3};
  CHECK_NOTHROW(check_points(points_view(xyz.data(), 2, 3)));
  CHECK_NOTHROW(check_points(points_view(xyz.data(), 3, 2)));
  CHECK_NOTHROW(check_points(PointsView{}));
}

TEST_CASE("check_points names the argument and the offending row") {
  std::vector<double> xyz{0, 0, 0, 1, 2, 3, 4, 5, 6};
  xyz[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(check_points(points_view(xyz.data(), 3, 3), "queries"), InvalidInput);
  CHECK_THROWS_WITH(check_points(points_view(xyz.data(), 3, 3), "queries"),
                    Catch::StartsWith("queries[1] is not finite"));
  xyz[4] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(check_points(points_view(xyz.data(), 3, 3)), Catch::Contains("points[1]"));
  CHECK_THROWS_WITH(check_points(points_view(xyz.data(), 2, 3), "points", 4),
                    Catch::Contains("at least 4"));
  CHECK_THROWS_WITH(check_points(points_view(xyz.data(), 2, 4)), Catch::Contains("2 or 3"));
}

TEST_CASE("check_radii: one rule for every radius, checked after the squaring") {
  const double top = max_radius();
  CHECK(std::isfinite(top * top));  // the largest accepted radius squares to a finite weight
  CHECK_FALSE(std::isfinite(std::nextafter(top, 2 * top) * std::nextafter(top, 2 * top)));
  std::vector<double> r{0, 1, top};
  CHECK_NOTHROW(check_radii(r.data(), 3, "radii"));
  for (const double bad : {std::nextafter(top, 2 * top), 1e155, -1.0,
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    r[1] = bad;
    CHECK_THROWS_AS(check_radii(r.data(), 3, "poles.radii"), InvalidInput);
    CHECK_THROWS_WITH(check_radii(r.data(), 3, "poles.radii"),
                      Catch::StartsWith("poles.radii[1] must be finite and >= 0, got ") &&
                          Catch::EndsWith("; its square is a power weight, so a radius is at "
                                          "most 1.3407807929942596e+154"));
  }
}
