// The exact medial axis of a union of balls (Amenta & Kolluri, "The medial
// axis of a union of balls", Comput. Geom. 20, 2001).
#pragma once

#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// The interior medial axis of a union of balls as a polygonal complex.
/// Its points are its own (not the balls' centres); every polygon is convex
/// and planar, listed in cyclic order; `triangles` fans each polygon from its
/// first vertex, and `edges` holds every polygon side, every fan diagonal and
/// the axis's bare edges, so (vertices, edges, triangles) is a simplicial
/// complex of the same Euler characteristic as (vertices, sides, polygons).
struct UnionMedialAxis {
  Matrix<double, 3> points;            ///< the vertices' positions
  std::vector<double> radii;           ///< per point: its distance to the union's boundary
  std::vector<index_t> vertices;       ///< 0-simplices: every point, 0 .. points.rows - 1
  Matrix<index_t, 2> edges;            ///< sorted rows, each once
  Matrix<index_t, 3> triangles;        ///< the polygons fanned
  std::vector<index_t> polygon_offsets;  ///< CSR: polygon k is polygon_indices[offsets[k] ..)
  std::vector<index_t> polygon_indices;
  index_t n_sides = 0;                 ///< distinct polygon sides and bare edges

  /// V - sides + polygons, equal to V - E + F of the fanned complex.
  index_t euler_characteristic() const {
    return static_cast<index_t>(vertices.size()) - edges.rows + triangles.rows;
  }
};

/// The medial axis M of the union U of the balls: the closure of the points of
/// U with two or more nearest points on its boundary. With K the dual shape
/// (the weighted alpha complex at 0, see dual_shape) and V the vertices of the
/// boundary of U (points on three spheres inside no ball: where the power edges
/// of K's triangles leave U), M is
///   - every simplex of K that is a face of no other simplex of K of higher
///     dimension and is not a tetrahedron (a lone ball's centre, the segment of
///     two balls' centres, a triangle of three), whole; and
///   - the Voronoi diagram of V (its faces, edges, vertices) inside the
///     tetrahedra of K.
/// The second part is computed tetrahedron by tetrahedron, clipping the tetrahedron by
/// the Voronoi cells of V that meet it (a walk over the Delaunay triangulation of V).
/// Any number of balls (none: an empty complex); hidden balls have no part.
/// @throws InvalidInput for bad balls (see check_balls)
SHAPEQUERY_EXPORT UnionMedialAxis union_medial_axis(const BallsView& balls);

}  // namespace shapequery
