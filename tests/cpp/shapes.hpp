// Closed-form test solids, written out by coordinates (independent of the library).
#pragma once

#include <cmath>
#include <vector>

#include "shapequery/types.hpp"

namespace shapes {

using shapequery::index_t;

struct Soup {
  std::vector<double> vertices;
  std::vector<index_t> offsets;  // empty for triangle meshes
  std::vector<index_t> indices;
  shapequery::MeshView view() const {
    const index_t n = static_cast<index_t>(vertices.size() / 3);
    if (offsets.empty())
      return shapequery::triangle_mesh_view(vertices.data(), n, indices.data(),
                                            static_cast<index_t>(indices.size() / 3));
    return shapequery::polygon_mesh_view(vertices.data(), n, offsets.data(), indices.data(),
                                         static_cast<index_t>(offsets.size()) - 1);
  }
};

// Regular tetrahedron: alternate corners of the cube [-1, 1]^3, outward.
inline Soup tetrahedron() {
  return {{1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1}, {}, {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2}};
}

// Unit cube as six outward quads.
inline Soup cube_quads() {
  return {{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1},
          {0, 4, 8, 12, 16, 20, 24},
          {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3}};
}

// Octahedron with vertices at +-e_i, outward.
inline Soup octahedron() {
  return {{1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1},
          {},
          {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5}};
}

}  // namespace shapes
