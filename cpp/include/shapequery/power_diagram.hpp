// Power diagrams (Laguerre / weighted Voronoi diagrams) of weighted points.
#pragma once

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/voronoi.hpp"

namespace shapequery {

/// Power diagram of weighted points (weights are squared radii, see
/// regular_triangulation): the dual of the regular triangulation. Its vertices
/// are the weighted circumcentres (equal power distance to the simplex's
/// points); hidden points have empty cells. Equal weights give voronoi(points).
/// @throws InvalidInput as regular_triangulation, or for bad bounds
SHAPEQUERY_EXPORT PowerDiagram power_diagram(const PointsView& points, const WeightsView& weights,
                                             const VoronoiOptions& options = {});

}  // namespace shapequery
