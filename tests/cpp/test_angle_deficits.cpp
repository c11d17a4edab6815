#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "shapes.hpp"
#include "shapequery/angle_deficits.hpp"

using namespace shapequery;
static const double pi = std::acos(-1.0);

TEST_CASE("platonic solids: the deficits of the closed forms") {
  for (double d : angle_deficits(shapes::tetrahedron().view())) CHECK(d == Approx(pi));
  for (double d : angle_deficits(shapes::cube_quads().view())) CHECK(d == Approx(pi / 2));
  for (double d : angle_deficits(shapes::octahedron().view())) CHECK(d == Approx(2 * pi / 3));
}

TEST_CASE("open mesh: Gauss-Bonnet rule sums to 2 pi chi, the closed rule does not") {
  // The cube without its top: chi = 8 - 12 + 5 = 1.
  auto soup = shapes::cube_quads();
  soup.indices.erase(soup.indices.begin() + 4, soup.indices.begin() + 8);
  soup.offsets = {0, 4, 8, 12, 16, 20};
  const auto d = angle_deficits(soup.view());
  CHECK(std::accumulate(d.begin(), d.end(), 0.0) == Approx(2 * pi));
  const auto closed = angle_deficits(soup.view(), {BoundaryRule::ignore});
  CHECK(std::accumulate(closed.begin(), closed.end(), 0.0) != Approx(2 * pi));
}

TEST_CASE("L-shaped hexagon: its reflex corner counts 3 pi / 2") {
  // Flat L: the deficit at a boundary vertex is pi - angle; at the reflex corner -pi/2.
  const std::vector<double> v = {0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0};
  const std::vector<index_t> offsets = {0, 6}, indices = {0, 1, 2, 3, 4, 5};
  const auto d = angle_deficits(polygon_mesh_view(v.data(), 6, offsets.data(), indices.data(), 1));
  CHECK(d[3] == Approx(pi - 1.5 * pi));
  CHECK(d[0] == Approx(pi / 2));
  CHECK(std::accumulate(d.begin(), d.end(), 0.0) == Approx(2 * pi));  // a disc: chi = 1
}

TEST_CASE("open tetrahedron: pi at the apex, pi/3 on the boundary, 2 pi chi in all") {
  auto soup = shapes::tetrahedron();
  soup.indices.resize(9);  // drop the face (1, 3, 2): vertex 0 keeps all its faces
  const auto d = angle_deficits(soup.view());
  CHECK(d[0] == Approx(pi));
  for (int v = 1; v < 4; ++v) CHECK(d[v] == Approx(pi / 3));
  CHECK(std::accumulate(d.begin(), d.end(), 0.0) == Approx(2 * pi));  // chi = 4 - 6 + 3
}

TEST_CASE("a zero-length edge: its corners share what the triangle leaves") {
  // Triangle (0, 1, 2) with vertices 0 and 1 at the same place, inside a closed
  // tetrahedron-like fan; both deficit rules must agree on a closed mesh.
  const std::vector<double> v = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<index_t> f = {0, 1, 2, 0, 2, 3, 1, 3, 2, 0, 3, 1};
  const auto mesh = triangle_mesh_view(v.data(), 4, f.data(), 4);
  const auto bonnet = angle_deficits(mesh);
  const auto closed = angle_deficits(mesh, {BoundaryRule::ignore});
  for (int i = 0; i < 4; ++i) CHECK(bonnet[i] == Approx(closed[i]).margin(1e-12));
  CHECK(std::accumulate(bonnet.begin(), bonnet.end(), 0.0) == Approx(4 * pi));
}
