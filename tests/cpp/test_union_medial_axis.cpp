#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/union_medial_axis.hpp"

using namespace shapequery;

TEST_CASE("union_medial_axis: one ball is its centre", "[union_medial_axis]") {
  const std::vector<double> c{1, -2, 0.5}, r{0.7};
  const UnionMedialAxis m = union_medial_axis(balls_view(c.data(), r.data(), 1));
  REQUIRE(m.points.rows == 1);
  CHECK(m.points.data == c);
  CHECK(m.radii == r);
  CHECK(m.edges.rows == 0);
  CHECK(m.euler_characteristic() == 1);
}

TEST_CASE("union_medial_axis: two balls that meet give the segment of their centres",
          "[union_medial_axis]") {
  // One centre inside the other ball too: the segment is still all of the axis.
  for (const double d : {1.5, 0.8}) {
    const std::vector<double> c{0, 0, 0, d, 0, 0}, r{1, 0.6};
    const UnionMedialAxis m = union_medial_axis(balls_view(c.data(), r.data(), 2));
    REQUIRE(m.points.rows == 2);
    REQUIRE(m.edges.rows == 1);
    CHECK(m.polygon_offsets.size() == 1);
    std::vector<double> xs{m.points(0, 0), m.points(1, 0)};
    std::sort(xs.begin(), xs.end());
    CHECK(xs == std::vector<double>{0, d});
    CHECK(m.euler_characteristic() == 1);
  }
}

TEST_CASE("union_medial_axis: four balls on a regular tetrahedron give a cone over its edges",
          "[union_medial_axis]") {
  const double a = 1.5, s = a / std::sqrt(8.0);
  const std::vector<double> c{s, s, s, s, -s, -s, -s, s, -s, -s, -s, s};
  const std::vector<double> r{1, 1, 1, 1};
  const UnionMedialAxis m = union_medial_axis(balls_view(c.data(), r.data(), 4));
  CHECK(m.points.rows == 5);
  CHECK(m.edges.rows == 10);
  CHECK(m.polygon_offsets.size() == 7);
  CHECK(m.euler_characteristic() == 1);
  // The apex (the only point nearer the boundary than a radius): the four vertices are that far.
  const double apex = a / std::sqrt(24.0) + std::sqrt(1 - a * a / 3);
  CHECK(*std::min_element(m.radii.begin(), m.radii.end()) == Approx(apex).epsilon(1e-12));
}

TEST_CASE("union_medial_axis: bad balls are refused", "[union_medial_axis]") {
  const std::vector<double> c{0, 0, 0, 1, 0, 0}, r{1, -1};
  CHECK_THROWS_AS(union_medial_axis(balls_view(c.data(), r.data(), 2)), InvalidInput);
}
