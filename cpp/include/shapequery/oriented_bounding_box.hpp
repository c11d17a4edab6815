// Oriented bounding boxes of a 3-D point set.
#pragma once

#include <array>
#include <cstdint>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"

namespace shapequery {

enum class BoxMethod {
  /// Axes: the eigenvectors of the covariance of the input points.
  pca,
  /// The best of: PCA axes, and for the 64 largest hull faces the box with a face
  /// on that face (minimal-area rectangle of the projection, rotating calipers);
  /// then a local rotation search from the best of them. A heuristic.
  fast,
  /// The best of: PCA axes; every hull face as above (exact over that family,
  /// which is what trimesh and Open3D search) while there are at most
  /// 2e7 / n_hull_vertices faces (about 3000 hull vertices), else that many of the
  /// largest faces (points on a sphere would take hours); every axis perpendicular to two
  /// of the longest hull edges (up to 48), with the optimal rectangle about it (the
  /// family that holds the regular tetrahedron's optimum); then a local rotation
  /// search from the best eight (two on hulls of over 20000 vertices). A heuristic:
  /// NOT proven minimal (see `exact`).
  search,
  /// The minimum-volume box. O'Rourke (1985): a minimal box has two adjacent
  /// faces each flush with a hull edge. For every pair of hull edges the boxes
  /// with the first on one face and the second on an adjacent face form a
  /// one-parameter family, over which the volume (a ratio of polynomials between
  /// the breakpoints where a supporting vertex changes) is minimised exactly;
  /// the face-flush boxes are ends of these families. Floating-point arithmetic, so
  /// minimal to rounding. Only the families whose lower bound (the product of the
  /// hull's least widths over the directions the family's axes can take) is below
  /// the best box so far are solved; an edge's partners come from Jylanki's
  /// sidepodal search over the hull graph. Worst case O(h^3) for h hull vertices.
  /// Axes by decreasing extent; the first two with their first nonzero component
  /// positive, the third their cross product.
  exact,
};

struct OrientedBoxOptions {
  BoxMethod method = BoxMethod::exact;
};

/// A box: centre + axes * diag(extents / 2) * [-1, 1]^3.
struct OrientedBox {
  std::array<double, 3> center{};
  /// Row-major 3 x 3 rotation matrix whose columns are the box axes (det = +1).
  std::array<double, 9> axes{};
  /// Full side lengths along the three axes.
  std::array<double, 3> extents{};
  double volume = 0;
};

/// Oriented bounding box of `points` (n x 3).
/// @throws DegenerateInput for fewer than 4 points or points that do not span 3-D
SHAPEQUERY_EXPORT OrientedBox oriented_bounding_box(const PointsView& points,
                                                    const OrientedBoxOptions& options = {});

}  // namespace shapequery
