#include "shapequery/regular_triangulation.hpp"

#include "detail/regular_triangulation.hpp"
#include "detail/vertex_groups.hpp"

namespace shapequery {

Triangulation regular_triangulation(const PointsView& points, const WeightsView& weights_in,
                                    const DelaunayOptions& options) {
  check_points(points, "points");
  check_length("weights", points.n, "point", weights_in.n);
  const double* weights = weights_in.data;
  detail::check_weights(weights, points.n);
  if (points.dim == 2) {
    detail::Regular2 tr;
    detail::insert_points<detail::Regular2, 2>(tr, points, weights);
    return detail::extract_2(tr, points, weights);
  }
  const int threads = detail::triangulation_threads(points.n, options.threads);
  return detail::with_triangulation_3<detail::Regular3, detail::Regular3Parallel>(
      points, weights, threads, [&](auto& tr) { return detail::extract_3(tr, points, weights); });
}

}  // namespace shapequery
