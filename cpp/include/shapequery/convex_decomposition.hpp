// The solid a closed mesh bounds, cut into convex pieces (the lecture's
// centroid method 3b), exactly: CGAL's Nef polyhedra and their
// convex_decomposition_3 over exact rational arithmetic.
#pragma once

#include <array>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Convex pieces whose union is the solid and whose interiors are disjoint.
/// The pieces are stacked: piece p owns vertices [vertex_offsets[p],
/// vertex_offsets[p + 1]) and triangles [triangle_offsets[p],
/// triangle_offsets[p + 1]), whose indices point into `vertices` (not local).
struct ConvexDecomposition {
  /// Every piece's vertices: the extreme points of the piece (none lies inside
  /// one of its edges or faces), exact rationals rounded to double.
  Matrix<double, 3> vertices;
  /// Each piece's boundary as outward triangles (its convex hull, exact).
  Matrix<index_t, 3> triangles;
  std::vector<index_t> vertex_offsets{0};    ///< n_pieces + 1 entries
  std::vector<index_t> triangle_offsets{0};  ///< n_pieces + 1 entries
  std::vector<double> volumes;               ///< of every piece
  /// The exact centre of mass of every piece (a fan of tetrahedra).
  Matrix<double, 3> centers;
  /// The lecture's method 2 for every piece: the area-weighted mean of its
  /// faces' centroids (the centre of the piece's surface, not of its volume).
  Matrix<double, 3> surface_centers;
  /// Method 3b with the exact centres: the volume-weighted mean of `centers`,
  /// which is the solid's centre of mass.
  std::array<double, 3> center{};
  /// Method 3b as the lecture states it: the volume-weighted mean of `surface_centers`.
  std::array<double, 3> surface_center{};
  double volume = 0;  ///< the sum of `volumes`: the solid's volume
  /// Pieces dropped as slivers: a volume, from the rounded vertices, of at most
  /// 1e-14 of the solid's (walls from edges reflex by a rounding error cut them).
  index_t slivers = 0;

  index_t n_pieces() const { return static_cast<index_t>(volumes.size()); }
};

/// Cuts the solid a closed mesh bounds into convex pieces (Hachenberger's
/// decomposition: O(r^2) pieces for r reflex edges). Polygons are first fanned
/// about their vertex centroid, as every query does, or, where that fan folds
/// (a non-convex polygon), about the first of their vertices from which they
/// are star-shaped. The mesh must be closed,
/// edge- and vertex-manifold, consistently oriented (either way: an inward mesh
/// is turned) and free of self-intersections and degenerate faces; all of it is
/// checked before CGAL sees the mesh. Costly: exact arithmetic on one core, 20-90 ms
/// of CPU per polygon of curved surface, more per polygon as the mesh grows (a
/// 512-quad torus: 27 s, 1292 pieces); practical up to about a thousand such polygons.
/// @throws NotClosed for boundary or non-manifold edges or inconsistent orientation
/// @throws InvalidInput for bad layout, a non-manifold vertex, a polygon
///         star-shaped from neither its centroid nor a vertex, a degenerate
///         (zero-area) face, two faces that intersect, or components whose
///         orientations contradict each other (the pieces' volume then differs
///         from the enclosed volume)
/// @throws DegenerateInput for a mesh with no faces
SHAPEQUERY_EXPORT ConvexDecomposition convex_decomposition(const MeshView& mesh);

}  // namespace shapequery
