// What the two halves of oriented_bounding_box share: the heuristic searches
// (oriented_bounding_box.cpp) and O'Rourke's exact solver (detail/obb_exact.cpp),
// which falls back on the heuristics' rotating calipers where its family of
// boxes degenerates. Private to the library.
#pragma once

#include <array>
#include <vector>

#include "detail/geometry.hpp"
#include "detail/hull3.hpp"

namespace shapequery::detail {

using Frame = std::array<Vec3, 3>;  // orthonormal, right-handed

/// A box's axes and its volume about the points it was measured on.
struct BoxCandidate {
  Frame axes;
  double volume;
};

inline Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

/// The volume of the smallest box with axes `f` that holds `pts`.
double box_volume(const std::vector<Vec3>& pts, const Frame& f);

/// The box with third axis n (unit) and the minimal-area rectangle of the
/// projection of `pts` on the plane of n (rotating calipers).
BoxCandidate best_about(const std::vector<Vec3>& pts, const Vec3& n);

/// The minimum-volume box of the points `raw` (the positions of `hull`'s
/// vertices, from `points`); volume HUGE_VAL when no edge pair gave a box.
BoxCandidate exact_box(const PointsView& points, const HullTriangles& hull,
                       const std::vector<Vec3>& raw);

}  // namespace shapequery::detail
