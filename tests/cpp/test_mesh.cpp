#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "shapes.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"

using namespace shapequery;

TEST_CASE("check_mesh accepts valid meshes") {
  CHECK_NOTHROW(check_mesh(shapes::tetrahedron().view()));
  CHECK_NOTHROW(check_mesh(shapes::cube_quads().view()));
  CHECK_NOTHROW(check_mesh(MeshView{}));
}

TEST_CASE("check_mesh names the offending element") {
  auto soup = shapes::tetrahedron();
  soup.indices[7] = 4;
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("faces[2]") && Catch::Contains("4"));
  soup.indices[7] = -1;
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("negative"));
  soup = shapes::tetrahedron();
  soup.vertices[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(check_mesh(soup.view()), InvalidInput);
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("vertices[1]"));
  soup.vertices[4] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("vertices[1]"));
}

TEST_CASE("check_mesh rejects bad polygon offsets") {
  auto soup = shapes::cube_quads();
  soup.offsets[0] = 1;
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("offsets[0]"));
  soup = shapes::cube_quads();
  soup.offsets[2] = 6;  // face 1 gets 2 vertices
  CHECK_THROWS_WITH(check_mesh(soup.view()), Catch::Contains("faces[1] has 2 vertices"));
}
