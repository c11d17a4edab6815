#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "shapes.hpp"
#include "shapequery/centroid.hpp"
#include "shapequery/convex_decomposition.hpp"
#include "shapequery/error.hpp"

using namespace shapequery;

namespace {
// A counter-clockwise outline extruded to `height`, as outward triangles; `caps`
// triangulates the outline (a non-convex one folds when fanned about its centroid).
shapes::Soup prism(const std::vector<std::array<double, 2>>& outline,
                   const std::vector<std::array<index_t, 3>>& caps, double height) {
  shapes::Soup s;
  const auto n = static_cast<index_t>(outline.size());
  for (double z : {0.0, height})
    for (const auto& p : outline) s.vertices.insert(s.vertices.end(), {p[0], p[1], z});
  for (const auto& t : caps) {
    s.indices.insert(s.indices.end(), {t[2], t[1], t[0]});
    s.indices.insert(s.indices.end(), {t[0] + n, t[1] + n, t[2] + n});
  }
  for (index_t i = 0; i < n; ++i) {
    const index_t j = (i + 1) % n;
    s.indices.insert(s.indices.end(), {i, j, j + n, i, j + n, i + n});
  }
  return s;
}

// The 2 x 2 square without its quarter x > 1, y > 1: area 3, centroid (5/6, 5/6).
shapes::Soup l_prism(double height) {
  return prism({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
               {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}, height);
}

double tetrahedra_volume(const ConvexDecomposition& d, index_t piece) {
  double six = 0;
  const double* a = d.vertices.row(d.vertex_offsets[piece]);
  for (index_t t = d.triangle_offsets[piece]; t < d.triangle_offsets[piece + 1]; ++t) {
    const double* p = d.vertices.row(d.triangles(t, 0));
    const double* q = d.vertices.row(d.triangles(t, 1));
    const double* r = d.vertices.row(d.triangles(t, 2));
    const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    const double v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    const double w[3] = {r[0] - a[0], r[1] - a[1], r[2] - a[2]};
    six += u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0]);
  }
  return six / 6;
}
}  // namespace

TEST_CASE("an L-shaped prism: two pieces or more, volume 3 h, centre (5/6, 5/6, h/2)") {
  for (double h : {1.0, 2.5}) {
    const shapes::Soup s = l_prism(h);
    const ConvexDecomposition d = convex_decomposition(s.view());
    CHECK(d.n_pieces() >= 2);
    REQUIRE(d.vertex_offsets.size() == static_cast<std::size_t>(d.n_pieces() + 1));
    double sum = 0;
    for (index_t p = 0; p < d.n_pieces(); ++p) {
      CHECK(tetrahedra_volume(d, p) == Approx(d.volumes[p]).epsilon(1e-12));
      CHECK(d.volumes[p] > 0);
      sum += d.volumes[p];
    }
    CHECK(sum == Approx(3 * h).epsilon(1e-13));
    CHECK(d.volume == Approx(3 * h).epsilon(1e-13));
    CHECK(d.center[0] == Approx(5.0 / 6).epsilon(1e-13));
    CHECK(d.center[1] == Approx(5.0 / 6).epsilon(1e-13));
    CHECK(d.center[2] == Approx(h / 2).epsilon(1e-13));
    const Centroid c = centroid(s.view(), {CentroidMethod::convex_decomposition});
    CHECK(c.point == d.center);
  }
}

TEST_CASE("a tetrahedron is one piece; method 2 is its surface centroid, not its centre") {
  const shapes::Soup t = shapes::tetrahedron();  // regular: both centres at the origin
  const ConvexDecomposition d = convex_decomposition(t.view());
  REQUIRE(d.n_pieces() == 1);
  CHECK(d.vertices.rows == 4);
  CHECK(d.triangles.rows == 4);
  CHECK(d.volume == Approx(8.0 / 3).epsilon(1e-14));
  for (int i = 0; i < 3; ++i) {
    CHECK(d.center[i] == Approx(0).margin(1e-15));
    CHECK(d.surface_center[i] == Approx(0).margin(1e-15));
  }
  const shapes::Soup right{
      {0, 0, 0, 3, 0, 0, 0, 2, 0, 0, 0, 1}, {}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}};
  const ConvexDecomposition r = convex_decomposition(right.view());
  CHECK(r.center[0] == Approx(0.75).epsilon(1e-14));  // the mean of the corners
  CHECK(r.surface_center[0] != Approx(0.75).epsilon(1e-3));
}

TEST_CASE("bad solids are refused before CGAL sees them") {
  shapes::Soup open = l_prism(1.0);
  open.indices.resize(open.indices.size() - 6);  // the last side's two triangles
  CHECK_THROWS_AS(convex_decomposition(open.view()), NotClosed);
  shapes::Soup two = l_prism(1.0);
  const shapes::Soup moved = l_prism(1.0);
  const auto n = static_cast<index_t>(two.vertices.size() / 3);
  for (std::size_t i = 0; i < moved.vertices.size(); ++i)
    two.vertices.push_back(moved.vertices[i] + (i % 3 == 0 ? 0.5 : 0.0));
  for (index_t v : moved.indices) two.indices.push_back(v + n);
  CHECK_THROWS_WITH(convex_decomposition(two.view()), Catch::Contains("intersect"));
  const shapes::Soup empty{{0, 0, 0}, {}, {}};
  CHECK_THROWS_AS(convex_decomposition(empty.view()), DegenerateInput);
}
