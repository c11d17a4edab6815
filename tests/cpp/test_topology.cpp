#include <catch2/catch.hpp>

#include "shapes.hpp"
#include "shapequery/topology.hpp"

using namespace shapequery;

TEST_CASE("cube quads: a closed oriented genus-0 surface") {
  const Topology t = topology(shapes::cube_quads().view());
  CHECK(t.vertices == 8);
  CHECK(t.edges == 12);
  CHECK(t.faces == 6);
  CHECK(t.euler_characteristic == 2);
  CHECK(t.is_closed);
  CHECK(t.is_oriented);
  CHECK(t.has_genus);
  CHECK(t.genus == 0);
}

TEST_CASE("two tetrahedra sharing a vertex: one component, a non-manifold vertex") {
  auto soup = shapes::tetrahedron();
  const std::size_t n = soup.vertices.size() / 3;
  // copy shifted by (2, 0, 0) around vertex 0 = (1, 1, 1): reuse vertex 0
  for (int v = 1; v < 4; ++v)
    for (int c = 0; c < 3; ++c) soup.vertices.push_back(soup.vertices[3 * v + c] + (c == 0 ? 2 : 0));
  const std::vector<index_t> base = soup.indices;
  for (index_t i : base) soup.indices.push_back(i == 0 ? 0 : i + static_cast<index_t>(n) - 1);
  const Topology t = topology(soup.view());
  CHECK(t.components == 1);
  CHECK(t.edge_connected_components == 2);
  CHECK(t.non_manifold_vertices == 1);
  CHECK_FALSE(t.is_vertex_manifold);
  CHECK_FALSE(t.has_genus);
  CHECK(t.euler_characteristic == 3);
}

TEST_CASE("a flipped face breaks orientation and an open face leaves a boundary loop") {
  auto soup = shapes::tetrahedron();
  std::swap(soup.indices[0], soup.indices[1]);
  CHECK_FALSE(topology(soup.view()).is_oriented);
  soup = shapes::tetrahedron();
  soup.indices.resize(9);
  const Topology t = topology(soup.view());
  CHECK(t.boundary_edges == 3);
  CHECK(t.boundary_loops == 1);
  CHECK_FALSE(t.is_closed);
  CHECK(t.genus == 0);
}
