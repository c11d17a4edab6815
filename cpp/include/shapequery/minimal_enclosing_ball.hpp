// The smallest ball enclosing a point set, or a set of balls.
#pragma once

#include <array>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// A ball; `support` lists the input indices on its boundary that determine it.
struct Ball {
  std::array<double, 3> center{};
  double radius = 0;
  std::vector<index_t> support;
};

/// Smallest ball enclosing `points` (n >= 1, n x 3): every point lies within
/// radius * (1 + 1e-12) of the centre, and the radius is minimal up to rounding.
/// Welzl's algorithm with move-to-front and pivoting (Gaertner) on a subset, inside
/// Clarkson-style rounds that stream all points once per round (in parallel).
/// @throws InvalidInput for no points, 2 columns or non-finite coordinates
SHAPEQUERY_EXPORT Ball minimal_enclosing_ball(const PointsView& points);

/// Smallest ball enclosing the balls (n >= 1); radii finite and >= 0.
/// CGAL's Min_sphere_of_spheres_d (farthest-first heuristic, double arithmetic).
/// @throws InvalidInput for no balls or bad balls (see check_balls)
SHAPEQUERY_EXPORT Ball minimal_enclosing_ball(const BallsView& balls);

}  // namespace shapequery
