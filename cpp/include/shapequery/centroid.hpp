// The centroid of a mesh by the lecture's methods side by side: vertices,
// surface, Monte Carlo, volume (Mirtich).
#pragma once

#include <array>
#include <cstdint>

#include "shapequery/export.hpp"
#include "shapequery/mass_properties.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

enum class CentroidMethod {
  vertices,     ///< method 1: the mean of the vertices used by a face
  surface,      ///< method 2: the area-weighted mean of the faces' centroids
  monte_carlo,  ///< method 3a: the mean of random points of the bounding box inside the solid
  volume,       ///< method 4: the centre of mass of the solid (mass_properties)
  /// method 3b: the volume-weighted mean of the exact centres of convex pieces
  /// (convex_decomposition; exact, and costly)
  convex_decomposition,
};

struct CentroidOptions {
  CentroidMethod method = CentroidMethod::volume;
  /// monte_carlo: points drawn uniformly in the bounding box (at least 1).
  index_t samples = 100000;
  /// monte_carlo: seed of the generator (same seed, same answer).
  std::uint64_t seed = 0;
  /// volume: the closure check of mass_properties.
  Closure closure = Closure::manifold;
};

struct Centroid {
  std::array<double, 3> point{};
  /// monte_carlo: standard error of each coordinate (sample standard deviation
  /// of the inside points over the square root of their count); 0 otherwise.
  std::array<double, 3> standard_error{};
  index_t samples = 0;  ///< monte_carlo: points drawn
  index_t inside = 0;   ///< monte_carlo: of which inside
};

/// @throws InvalidInput for a bad mesh or option; DegenerateInput when the
///         method's weights vanish (no vertices, zero area, zero volume, no
///         sample inside); NotClosed for volume, monte_carlo and
///         convex_decomposition on an open mesh; what convex_decomposition throws
SHAPEQUERY_EXPORT Centroid centroid(const MeshView& mesh, const CentroidOptions& options = {});

}  // namespace shapequery
