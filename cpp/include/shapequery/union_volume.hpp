// Volume of a union of balls: exact, from the power diagram of the balls, or
// Monte Carlo with a one-sigma error bar.
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

enum class UnionVolumeMethod {
  /// Sum over the balls of vol(ball ∩ its power cell), each in closed form.
  exact,
  /// Balls drawn in proportion to their volume, a uniform point in the ball,
  /// weighted by 1 / (number of balls containing it): unbiased.
  monte_carlo,
};

struct UnionVolumeOptions {
  UnionVolumeMethod method = UnionVolumeMethod::exact;
  /// Monte Carlo: number of sample points (>= 2).
  index_t samples = 1000000;
  /// Monte Carlo: seed of the mt19937_64 generator (same seed, same answer).
  std::uint64_t seed = 0;
  /// Worker threads for the regular triangulation (see DelaunayOptions).
  int threads = 0;
};

struct UnionVolume {
  double volume = 0;
  /// One-sigma error of `volume` (0 for the exact method).
  double standard_error = 0;
  /// Exact method: vol(ball i ∩ power cell i) per ball, summing to `volume`
  /// (0 for hidden balls and for all but the first of identical balls).
  /// Empty for Monte Carlo.
  std::vector<double> ball_volumes;
};

/// Volume of the union of the balls.
/// Exact: the power cell of every ball from the regular triangulation of the
/// centres weighted by radii^2 (balls whose centres do not span 3-D, or fewer
/// than 4, use the pairs of intersecting balls instead); each ball is cut by
/// the power planes of its neighbours that cross it and the volume of the cut
/// ball is integrated in closed form face by face (divergence theorem about the
/// centre), so the error is rounding only.
/// @throws InvalidInput for bad balls (see check_balls) or fewer than 2
///         Monte Carlo samples
SHAPEQUERY_EXPORT UnionVolume union_volume(const BallsView& balls,
                                           const UnionVolumeOptions& options = {});

}  // namespace shapequery
