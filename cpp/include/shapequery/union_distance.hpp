// Distances between a union of balls and points: the signed distance of
// points to the union's boundary, and how far the union's boundary strays from
// a sample (a one-sided Hausdorff distance).
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Signed distance from each point to the boundary of the union of the balls,
/// positive outside. Outside the union it is exact: min_i(|x - c_i| - r_i).
/// Inside it is exact as well: the boundary is the union of the spheres' parts
/// inside their own power cells (from the regular triangulation of the balls,
/// or the pairs of intersecting balls when the centres do not span 3-D), and
/// the nearest point of such a patch is the sphere's nearest point, or the
/// nearest point of its circle with a neighbour, or a point where a third
/// sphere (a common neighbour) crosses that circle. A ball tree finds the
/// spheres within reach, doubling the reach from twice the depth of the
/// deepest ball until a candidate is found within it. Parallel over the points.
/// @throws InvalidInput for bad balls (see check_balls) or non-finite points
SHAPEQUERY_EXPORT std::vector<double> union_distance(const BallsView& balls,
                                                     const PointsView& points);

struct UnionBoundaryDistanceOptions {
  /// Points drawn uniformly on every sphere (>= 1); those inside another ball
  /// are dropped, the rest lie on the union's boundary.
  index_t per_ball = 64;
  /// Seed of the mt19937_64 generator (same seed, same points).
  std::uint64_t seed = 0;
};

struct UnionBoundaryDistance {
  /// max and mean over the boundary points of the distance to the nearest sample
  /// (0 and 0 when no boundary point was drawn).
  double max = 0;
  double mean = 0;
  /// The boundary points (k x 3), the ball each lies on, and its distance to
  /// the nearest sample.
  Matrix<double, 3> points;
  std::vector<index_t> ball;
  std::vector<double> distances;
};

/// Hausdorff-style distance from the boundary of the union of the balls to the
/// samples: points drawn on the spheres, kept where they are inside no other
/// ball (on the union's boundary), each measured to its nearest sample (a
/// tree over the samples).
/// @throws InvalidInput for bad balls or samples, or per_ball < 1
SHAPEQUERY_EXPORT UnionBoundaryDistance union_boundary_distance(
    const BallsView& balls, const PointsView& samples,
    const UnionBoundaryDistanceOptions& options = {});

}  // namespace shapequery
