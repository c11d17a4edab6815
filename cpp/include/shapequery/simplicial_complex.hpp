// Simplicial complexes in 3-D over a caller's vertex array: the dual shape of
// a union of balls, the power shape of the poles.
#pragma once

#include <vector>

#include "shapequery/types.hpp"

namespace shapequery {

/// Simplices of every dimension, as indices into the caller's vertex array.
/// A face of a listed simplex is listed too (the set is closed under faces).
struct SimplicialComplex {
  std::vector<index_t> vertices;    ///< 0-simplices
  std::vector<index_t> edges;       ///< 2 per edge
  std::vector<index_t> triangles;   ///< 3 per triangle
  std::vector<index_t> tetrahedra;  ///< 4 per tetrahedron

  index_t n_vertices() const { return static_cast<index_t>(vertices.size()); }
  index_t n_edges() const { return static_cast<index_t>(edges.size()) / 2; }
  index_t n_triangles() const { return static_cast<index_t>(triangles.size()) / 3; }
  index_t n_tetrahedra() const { return static_cast<index_t>(tetrahedra.size()) / 4; }

  /// V - E + F - T: the Euler characteristic, a homotopy invariant.
  index_t euler_characteristic() const {
    return n_vertices() - n_edges() + n_triangles() - n_tetrahedra();
  }
};

}  // namespace shapequery
