#include "shapequery/dual_shape.hpp"

#include <algorithm>
#include <string>

#include "detail/alpha_complex.hpp"
#include "detail/regular_triangulation.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

SimplicialComplex dual_shape(const BallsView& balls) {
  check_balls(balls);
  const PointsView& centers = balls.centers;
  const double* radii = balls.radii.data;
  std::vector<double> weights(static_cast<std::size_t>(centers.n));
  for (index_t i = 0; i < centers.n; ++i) weights[i] = radii[i] * radii[i];
  const int threads = detail::triangulation_threads(centers.n, 0);
  return detail::with_triangulation_3<detail::Regular3, detail::Regular3Parallel>(
      centers, weights.data(), threads, [&](auto& rt) {
        if (rt.dimension() < 3)
          throw DegenerateInput(
              "centers: the dual shape needs balls whose centres span 3-D; got " +
              std::to_string(centers.n) + " balls (" + std::to_string(rt.number_of_vertices()) +
              " after hidden and identical ones) spanning " +
              std::to_string(std::max(rt.dimension(), 0)) + " dimensions");
        // Merged identical balls: every vertex named by the smallest of its inputs.
        detail::map_vertices(rt, rt.finite_vertex_handles(), centers, weights.data(),
                             static_cast<index_t>(rt.number_of_vertices()));
        return detail::alpha_complex_at_zero(rt, centers.n).complex;
      });
}

}  // namespace shapequery
