#include "shapequery/power_diagram.hpp"

#include "detail/diagram.hpp"
#include "shapequery/regular_triangulation.hpp"

namespace shapequery {

PowerDiagram power_diagram(const PointsView& points, const WeightsView& weights,
                           const VoronoiOptions& options) {
  check_points(points, "points");
  detail::check_bounds(options, points.dim);
  return detail::dual_diagram(regular_triangulation(points, weights, {options.threads}), points,
                              weights.data, options);
}

}  // namespace shapequery
