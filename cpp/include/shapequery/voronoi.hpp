// Voronoi diagrams (and power diagrams, their weighted form) of 2-D and 3-D
// points, dual to the (regular) Delaunay triangulation; cells optionally
// clipped to a box, or to a convex polytope inside the box.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shapequery/delaunay.hpp"
#include "shapequery/export.hpp"
#include "shapequery/points.hpp"

namespace shapequery {

/// Cells clipped to the bounds, as closed convex polygons (2-D) / polyhedra (3-D).
/// Cell i is {x in bounds : power distance to point i <= to every other point};
/// points outside the bounds still get their cell's part inside (possibly
/// empty), so the volumes sum to the volume of the bounds. Duplicates that are
/// not their group's representative, and hidden points, get empty cells.
struct ClippedCells {
  std::vector<double> volumes;    ///< n: volume (3-D) or area (2-D)
  std::vector<double> centroids;  ///< n x dim; NaN for empty cells
  /// m x dim, the cells' corners (each cell its own). A cell inside the bounds
  /// is built from its ridges, so cospherical input gives it coincident
  /// corners and zero-area faces; cells that meet the bounds are clipped.
  std::vector<double> vertices;
  std::vector<index_t> vertex_offsets;  ///< n + 1 into vertices: the corners of cell i
  /// Faces of all cells (CSR into vertices): polygons counter-clockwise seen
  /// from outside the cell (3-D), or edges (2-D, 2 vertices, counter-clockwise
  /// around the cell).
  std::vector<index_t> face_offsets;
  std::vector<index_t> face_vertices;
  std::vector<index_t> face_neighbors;     ///< input index across each face, -1 on the bounds
  std::vector<index_t> cell_face_offsets;  ///< n + 1 into the faces
};

/// A Voronoi or power diagram. Vertex s is the (weighted) circumcentre of
/// simplex s of the triangulation, so vertices and simplices share indices.
struct PowerDiagram {
  Triangulation triangulation;
  std::vector<double> vertices;  ///< n_simplices x dim
  /// The vertices of each input point's cell (CSR, n + 1 offsets): 2-D in
  /// counter-clockwise order, 3-D ascending. Empty for merged duplicates and
  /// hidden points.
  std::vector<index_t> cell_offsets;
  std::vector<index_t> cell_vertices;
  std::vector<std::uint8_t> cell_unbounded;  ///< n: 1 for points on the convex hull
  /// One ridge per triangulation edge: the pair of input points, and the
  /// ridge's vertices in cyclic order (CSR); an unbounded ridge starts with -1
  /// (the point at infinity), as in scipy. In 3-D the polygon turns
  /// counter-clockwise about the direction from the first point to the second.
  Matrix<index_t, 2> ridge_points;  ///< one row per ridge, first < second
  std::vector<index_t> ridge_offsets;
  std::vector<index_t> ridge_vertices;
  bool clipped = false;
  ClippedCells cells;  ///< filled when bounds were given
};

struct VoronoiOptions {
  int threads = 0;  ///< as DelaunayOptions::threads; also used for the cells
  bool clip = false;         ///< clip cells to [lo, hi] (first dim entries)
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
  /// Optional extra half-spaces a . x <= b as rows (a_1..a_dim, b) that cut
  /// the box down to a convex polytope; k x (dim + 1) values.
  std::vector<double> halfspaces;
};

/// Voronoi diagram of 2-D or 3-D points (the dual of delaunay(points)).
/// @throws InvalidInput for bad points or bounds (lo < hi, finite)
/// @throws DegenerateInput as delaunay
SHAPEQUERY_EXPORT PowerDiagram voronoi(const PointsView& points,
                                       const VoronoiOptions& options = {});

}  // namespace shapequery
