#include <catch2/catch.hpp>
#include <cmath>

#include "shapes.hpp"
#include "shapequery/error.hpp"
#include "shapequery/sample_surface.hpp"

using namespace shapequery;

TEST_CASE("cube quads: samples lie on their face, about equally many per face") {
  const auto soup = shapes::cube_quads();
  const index_t n = 60000;
  const auto s = sample_surface(soup.view(), n, {7});
  REQUIRE(s.points.rows == n);
  std::vector<index_t> per_face(6, 0);
  for (index_t i = 0; i < n; ++i) {
    const index_t f = s.face_index[i];
    REQUIRE(f >= 0);
    REQUIRE(f < 6);
    ++per_face[f];
    // every face of the unit cube lies in a plane x, y or z = 0 or 1
    const index_t* face = soup.indices.data() + soup.offsets[f];
    for (int d = 0; d < 3; ++d) {
      const double c0 = soup.vertices[3 * face[0] + d];
      bool constant = true;
      for (int j = 1; j < 4; ++j) constant = constant && soup.vertices[3 * face[j] + d] == c0;
      if (constant) CHECK(s.points(i, d) == Approx(c0).margin(1e-15));
      CHECK(s.points(i, d) >= -1e-15);
      CHECK(s.points(i, d) <= 1 + 1e-15);
    }
  }
  for (index_t c : per_face) CHECK(std::abs(c - n / 6) < 5 * std::sqrt(n / 6.0));
}

TEST_CASE("same seed, same samples; another seed, others") {
  const auto soup = shapes::tetrahedron();
  const auto a = sample_surface(soup.view(), 70000, {3});
  const auto b = sample_surface(soup.view(), 70000, {3});
  const auto c = sample_surface(soup.view(), 70000, {4});
  CHECK(a.points.data == b.points.data);
  CHECK(a.face_index == b.face_index);
  CHECK(a.points.data != c.points.data);
}

TEST_CASE("zero area and negative counts are refused") {
  const std::vector<double> v = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const std::vector<index_t> f = {0, 1, 2};
  const auto flat = triangle_mesh_view(v.data(), 3, f.data(), 1);
  CHECK_THROWS_AS(sample_surface(flat, 10), DegenerateInput);
  CHECK(sample_surface(flat, 0).points.rows == 0);
  CHECK_THROWS_AS(sample_surface(shapes::tetrahedron().view(), -1), InvalidInput);
}
