#include <catch2/catch.hpp>
#include <vector>

#include "shapequery/convex_hull.hpp"
#include "shapequery/error.hpp"
#include "shapequery/in_convex_hull.hpp"

using namespace shapequery;

TEST_CASE("in_convex_hull on a tetrahedron: inside, outside, boundary") {
  const std::vector<double> tet{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const ConvexHull h = convex_hull(points_view(tet.data(), 4));
  const std::vector<double> q{0.1, 0.1, 0.1, 1, 1, 1, 0.5, 0.5, 0, -1e-300, 0.2, 0.2};
  const MeshView hull = triangle_mesh_view(h.vertices.data.data(), h.vertices.rows,
                                           h.triangles.data.data(), h.triangles.rows);
  const auto exact = in_convex_hull(hull, points_view(q.data(), 4), {0.0, true});
  CHECK(exact == std::vector<std::uint8_t>{1, 0, 1, 0});
  const auto loose = in_convex_hull(hull, points_view(q.data(), 4), {1e-9, false});
  CHECK(loose == std::vector<std::uint8_t>{1, 0, 1, 1});
  CHECK_THROWS_AS(in_convex_hull(hull, points_view(q.data(), 4), {-1.0, false}), InvalidInput);
  std::vector<index_t> open(h.triangles.data.begin(), h.triangles.data.end() - 3);
  const MeshView open_hull = triangle_mesh_view(h.vertices.data.data(), h.vertices.rows,
                                                open.data(), 3);
  CHECK_THROWS_WITH(in_convex_hull(open_hull, points_view(q.data(), 4)),
                    Catch::Contains("at least 4"));
  const std::vector<index_t> offsets{0, 3, 6, 9, 12};
  const MeshView polygons = polygon_mesh_view(h.vertices.data.data(), h.vertices.rows,
                                              offsets.data(), h.triangles.data.data(), 4);
  CHECK_THROWS_WITH(in_convex_hull(polygons, points_view(q.data(), 4)),
                    Catch::Contains("must be a triangle mesh"));
}
