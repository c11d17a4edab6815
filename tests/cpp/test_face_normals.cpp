#include <catch2/catch.hpp>
#include <cmath>

#include "shapes.hpp"
#include "shapequery/face_normals.hpp"

using namespace shapequery;

TEST_CASE("cube faces: unit areas and axis normals") {
  const auto soup = shapes::cube_quads();
  const auto areas = face_areas(soup.view());
  for (double a : areas) CHECK(a == Approx(1.0));
  const auto n = face_normals(soup.view());
  // face 0 is the bottom (z = 0), outward is -z; face 1 the top.
  CHECK(n(0, 2) == Approx(-1.0));
  CHECK(n(1, 2) == Approx(1.0));
  for (index_t f = 0; f < n.rows; ++f)
    CHECK(n(f, 0) * n(f, 0) + n(f, 1) * n(f, 1) + n(f, 2) * n(f, 2) == Approx(1.0));
}

TEST_CASE("non-planar quad: Newell normal is the normalised sum of its diagonals' cross product") {
  // (0,0,0), (1,0,0), (1,1,h), (0,1,0): Newell vector = d1 x d2 with d1 = p2 - p0, d2 = p3 - p1.
  const double h = 0.5;
  const std::vector<double> v = {0, 0, 0, 1, 0, 0, 1, 1, h, 0, 1, 0};
  const std::vector<index_t> offsets = {0, 4}, indices = {0, 1, 2, 3};
  const auto n = face_normals(polygon_mesh_view(v.data(), 4, offsets.data(), indices.data(), 1));
  // d1 = (1,1,h), d2 = (-1,1,0): d1 x d2 = (-h, -h, 2)
  const double len = std::sqrt(2 * h * h + 4);
  CHECK(n(0, 0) == Approx(-h / len));
  CHECK(n(0, 1) == Approx(-h / len));
  CHECK(n(0, 2) == Approx(2 / len));
}

TEST_CASE("zero-area face gets a zero normal") {
  const std::vector<double> v = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const std::vector<index_t> f = {0, 1, 2};
  const auto n = face_normals(triangle_mesh_view(v.data(), 3, f.data(), 1));
  CHECK(n(0, 0) == 0.0);
  CHECK(n(0, 1) == 0.0);
  CHECK(n(0, 2) == 0.0);
  CHECK(face_areas(triangle_mesh_view(v.data(), 3, f.data(), 1))[0] == 0.0);
}
