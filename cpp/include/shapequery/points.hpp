// Point sets, weighted points and balls: non-owning views of n points in 2 or
// 3 dimensions, of their weights, of n balls, and the input checks every
// point query runs first.
#pragma once

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Non-owning view of `n` points, row-major, `dim` (2 or 3) doubles per point.
struct PointsView {
  const double* data = nullptr;
  index_t n = 0;
  int dim = 3;

  const double* row(index_t i) const { return data + static_cast<std::size_t>(i) * dim; }
};

inline PointsView points_view(const double* data, index_t n, int dim = 3) {
  return PointsView{data, n, dim};
}

/// Throws InvalidInput when `points` has a dimension other than 2 or 3, a
/// negative count, fewer than `min_count` points, or a non-finite coordinate;
/// the message starts with `name` and names the first offending row, e.g.
/// "points[7] is not finite: (nan, 0, 1)".
SHAPEQUERY_EXPORT void check_points(const PointsView& points, const char* name = "points",
                                    index_t min_count = 0);

/// Non-owning view of the weights of weighted points, one per point (squared
/// radii: point p with weight w is the ball (p, sqrt(w))).
using WeightsView = VectorView<double>;

inline WeightsView weights_view(const double* data, index_t n) { return WeightsView{data, n}; }

/// Non-owning view of balls in 3-D: `centers` (n x 3) and one radius per centre.
struct BallsView {
  PointsView centers;
  VectorView<double> radii;

  index_t n() const { return centers.n; }
};

/// A view of `n` balls over `n x 3` centres and `n` radii.
inline BallsView balls_view(const double* centers, const double* radii, index_t n) {
  return BallsView{points_view(centers, n, 3), VectorView<double>{radii, n}};
}

/// Throws InvalidInput unless `got == n`, in the words every view of per-point
/// values uses: "radii must have shape (4,): one entry per center, got 3".
SHAPEQUERY_EXPORT void check_length(const char* name, index_t n, const char* per, index_t got);

/// The largest radius accepted anywhere: its square, the ball's power-diagram
/// weight, is the largest finite double (sqrt(DBL_MAX), about 1.34e154).
SHAPEQUERY_EXPORT double max_radius();

/// Throws InvalidInput naming the first radius (`name[i]`) that is negative, not
/// finite, or whose square overflows (above max_radius()): one rule for every
/// radius, checked after the squaring every power-diagram query does.
SHAPEQUERY_EXPORT void check_radii(const double* radii, index_t n, const char* name);

/// Throws InvalidInput unless the centres are finite 3-D points and the radii
/// are one value per centre that check_radii accepts (the first offending ball is named).
SHAPEQUERY_EXPORT void check_balls(const BallsView& balls);

}  // namespace shapequery
