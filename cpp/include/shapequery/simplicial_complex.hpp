// Simplicial complexes in 3-D over a caller's vertex array: the dual shape of
// a union of balls, the power shape of the poles.
#pragma once

#include <vector>

#include "shapequery/types.hpp"

namespace shapequery {

/// Simplices of every dimension, as indices into the caller's vertex array.
/// A face of a listed simplex is listed too (the set is closed under faces).
struct SimplicialComplex {
  std::vector<index_t> vertices;      ///< 0-simplices
  Matrix<index_t, 2> edges;           ///< one row per edge
  Matrix<index_t, 3> triangles;       ///< one row per triangle
  Matrix<index_t, 4> tetrahedra;      ///< one row per tetrahedron

  index_t n_vertices() const { return static_cast<index_t>(vertices.size()); }
  index_t n_edges() const { return edges.rows; }
  index_t n_triangles() const { return triangles.rows; }
  index_t n_tetrahedra() const { return tetrahedra.rows; }

  /// V - E + F - T: the Euler characteristic, a homotopy invariant.
  index_t euler_characteristic() const {
    return n_vertices() - n_edges() + n_triangles() - n_tetrahedra();
  }
};

}  // namespace shapequery
