// Regular (weighted Delaunay) triangulations of 2-D and 3-D weighted points.
#pragma once

#include "shapequery/delaunay.hpp"
#include "shapequery/export.hpp"
#include "shapequery/points.hpp"

namespace shapequery {

/// Regular triangulation of weighted points: CGAL's Regular_triangulation_2/3
/// over Epick. Weights are squared radii: point p with weight w is the ball
/// (p, sqrt(w)), and the power distance of x is |x - p|^2 - w (negative weights
/// allowed). Points whose power cell is empty are hidden: vertex_map is -1 for
/// them. Equal weights give the Delaunay triangulation.
/// @param weights  one finite value per point
/// @throws InvalidInput for non-finite coordinates or weights, or a length mismatch
/// @throws DegenerateInput when the non-hidden points do not span the space
SHAPEQUERY_EXPORT Triangulation regular_triangulation(const PointsView& points,
                                                      const WeightsView& weights,
                                                      const DelaunayOptions& options = {});

}  // namespace shapequery
