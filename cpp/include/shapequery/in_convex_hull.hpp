// Point-in-convex-hull: the lecture's half-space test, vectorised.
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

struct InConvexHullOptions {
  /// A query is inside when its signed distance to every face plane is at most
  /// `tolerance` (>= 0): the hull grown by `tolerance` along every face normal.
  double tolerance = 0;
  /// Decide with exact orientation predicates instead (tolerance ignored): a
  /// query inside or on the boundary of the closed hull is inside.
  bool exact = false;
};

/// 1 for every query inside the convex hull given as a triangle mesh (n x 3
/// vertices, m x 3 triangles: outward, closed and convex, as convex_hull
/// returns), else 0.
/// Finds for each query the face its ray from the hull's centre leaves through by
/// hill-climbing over the face graph (coplanar faces merged exactly), so one query
/// costs a few dot products. Outside is certified by a face plane farther than the
/// tolerance, inside by exact containment in the tetrahedron of the centre and a
/// triangle of the face found; queries certified neither way are checked against
/// every face, so the answer is always that of the full test.
/// @throws InvalidInput for polygons, bad shapes, non-finite values, indices out
///         of range, a negative tolerance, or a hull whose centre is not strictly inside
SHAPEQUERY_EXPORT std::vector<std::uint8_t> in_convex_hull(const MeshView& hull,
                                                           const PointsView& queries,
                                                           const InConvexHullOptions& options = {});

}  // namespace shapequery
