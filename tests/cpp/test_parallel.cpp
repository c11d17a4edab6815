// Meshes large enough for the parallel paths (more than 2^17 faces).
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <vector>

#include "shapequery/angle_deficits.hpp"
#include "shapequery/topology.hpp"
#include "shapequery/vertex_normals.hpp"

using namespace shapequery;

namespace {
// A triangulated torus of a x b quads, each split in two: chi = 0, genus 1.
struct Torus {
  std::vector<double> vertices;
  std::vector<index_t> triangles;
  Torus(int a, int b) {
    const double pi = std::acos(-1.0);
    for (int i = 0; i < a; ++i)
      for (int j = 0; j < b; ++j) {
        const double u = 2 * pi * i / a, w = 2 * pi * j / b, r = 1 + 0.4 * std::cos(w);
        vertices.insert(vertices.end(), {r * std::cos(u), r * std::sin(u), 0.4 * std::sin(w)});
      }
    const auto at = [&](int i, int j) { return static_cast<index_t>((i % a) * b + (j % b)); };
    for (int i = 0; i < a; ++i)
      for (int j = 0; j < b; ++j)
        triangles.insert(triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i, j + 1)});
  }
  MeshView view() const {
    return triangle_mesh_view(vertices.data(), static_cast<index_t>(vertices.size() / 3),
                              triangles.data(), static_cast<index_t>(triangles.size() / 3));
  }
};
}  // namespace

TEST_CASE("large torus: topology, Descartes and unit normals on the parallel paths") {
  const Torus torus(400, 200);  // 160,000 triangles
  const Topology t = topology(torus.view());
  CHECK(t.euler_characteristic == 0);
  CHECK(t.components == 1);
  CHECK(t.is_closed);
  CHECK(t.is_oriented);
  CHECK(t.genus == 1);
  const auto bonnet = angle_deficits(torus.view());
  const auto closed = angle_deficits(torus.view(), {BoundaryRule::ignore});
  CHECK(std::abs(std::accumulate(bonnet.begin(), bonnet.end(), 0.0)) < 1e-8);
  for (std::size_t v = 0; v < bonnet.size(); ++v) REQUIRE(bonnet[v] == Approx(closed[v]).margin(1e-12));
  const auto n = vertex_normals(torus.view());
  for (index_t v = 0; v < n.rows; ++v)
    REQUIRE(n(v, 0) * n(v, 0) + n(v, 1) * n(v, 1) + n(v, 2) * n(v, 2) == Approx(1.0));
}

TEST_CASE("large torus cut open: boundary loops and edge-connected components") {
  Torus torus(400, 200);
  // Remove the ring of quads i = 0: two boundary loops, still one component.
  torus.triangles.erase(torus.triangles.begin(), torus.triangles.begin() + 6 * 200);
  const Topology t = topology(torus.view());
  CHECK(t.boundary_loops == 2);
  CHECK(t.boundary_edges == 400);
  CHECK(t.components == 1);
  CHECK(t.edge_connected_components == 1);
  CHECK(t.euler_characteristic == 0);  // an annulus
  CHECK(t.genus == 0);
  const auto d = angle_deficits(torus.view());
  CHECK(std::abs(std::accumulate(d.begin(), d.end(), 0.0)) < 1e-8);
}
