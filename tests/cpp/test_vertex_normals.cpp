#include <catch2/catch.hpp>
#include <cmath>

#include "shapes.hpp"
#include "shapequery/vertex_normals.hpp"

using namespace shapequery;

TEST_CASE("octahedron vertex normals point along the vertex, for every weighting") {
  const auto soup = shapes::octahedron();
  for (auto w : {NormalWeighting::uniform, NormalWeighting::area,
                 NormalWeighting::area_per_vertex, NormalWeighting::angle}) {
    const auto n = vertex_normals(soup.view(), {w});
    for (index_t v = 0; v < n.rows; ++v)
      for (int c = 0; c < 3; ++c) CHECK(n(v, c) == Approx(soup.vertices[3 * v + c]).margin(1e-12));
  }
}

TEST_CASE("angle weighting ignores a fan split but uniform does not") {
  // A flat square (0..3) plus a vertical triangle on its edge 0-1; vertex 0's normal
  // mixes +z (square) and -y (triangle). Splitting the square into two triangles
  // keeps the angle-weighted normal and changes the uniform one.
  const std::vector<double> v = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0, 1};
  const std::vector<index_t> quad_offsets = {0, 4, 7};
  const std::vector<index_t> quad = {0, 1, 2, 3, 1, 0, 4};
  const std::vector<index_t> split = {0, 1, 2, 0, 2, 3, 1, 0, 4};
  const auto q = polygon_mesh_view(v.data(), 5, quad_offsets.data(), quad.data(), 2);
  const auto t = triangle_mesh_view(v.data(), 5, split.data(), 3);
  const auto qa = vertex_normals(q, {NormalWeighting::angle});
  const auto ta = vertex_normals(t, {NormalWeighting::angle});
  for (int c = 0; c < 3; ++c) CHECK(qa(0, c) == Approx(ta(0, c)).margin(1e-12));
  const auto qu = vertex_normals(q, {NormalWeighting::uniform});
  const auto tu = vertex_normals(t, {NormalWeighting::uniform});
  CHECK(std::abs(qu(0, 2) - tu(0, 2)) > 1e-3);
}

TEST_CASE("an unreferenced vertex gets a zero row") {
  auto soup = shapes::tetrahedron();
  soup.vertices.insert(soup.vertices.end(), {5, 5, 5});
  const auto n = vertex_normals(soup.view());
  REQUIRE(n.rows == 5);
  CHECK(n(4, 0) == 0.0);
  CHECK(n(4, 1) == 0.0);
  CHECK(n(4, 2) == 0.0);
}
