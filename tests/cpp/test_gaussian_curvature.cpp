#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "shapes.hpp"
#include "shapequery/error.hpp"
#include "shapequery/gaussian_curvature.hpp"

using namespace shapequery;

TEST_CASE("vertex areas sum to the surface area") {
  const auto soup = shapes::octahedron();  // 8 equilateral faces of side sqrt 2
  const double total = 8 * std::sqrt(3.0) / 4 * 2;
  for (auto kind : {VertexArea::barycentric, VertexArea::voronoi}) {
    const auto a = vertex_areas(soup.view(), kind);
    CHECK(std::accumulate(a.begin(), a.end(), 0.0) == Approx(total));
  }
}

TEST_CASE("voronoi areas need triangles") {
  CHECK_THROWS_AS(gaussian_curvature(shapes::cube_quads().view()), NotSupported);
  const auto k = gaussian_curvature(shapes::cube_quads().view(), {VertexArea::barycentric});
  for (double x : k) CHECK(x == Approx((std::acos(-1.0) / 2) / 0.75));
}
