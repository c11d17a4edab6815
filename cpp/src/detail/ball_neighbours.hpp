// The balls whose power planes can cut a ball: its neighbours in the regular
// triangulation of the balls (weights radii^2), or, when the centres do not
// span 3-D, the balls that meet it. Power cell i restricted to ball i (and to
// sphere i) is ball i (sphere i) cut by these planes alone. Shared by
// union_volume and union_distance; defined in union_volume.cpp.
#pragma once

#include <vector>

#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery::detail {

struct BallNeighbours {
  /// CSR: the neighbours of ball i are list[offsets[i] .. offsets[i + 1]).
  std::vector<index_t> offsets, list;
  /// false for hidden balls and for all but the first of identical balls:
  /// they have no power cell of their own.
  std::vector<char> keep;
};

BallNeighbours ball_neighbours(const PointsView& centers, const double* radii, int threads);

}  // namespace shapequery::detail
