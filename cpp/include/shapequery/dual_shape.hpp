// The dual shape (Edelsbrunner's dual complex) of a union of balls.
#pragma once

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/simplicial_complex.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// The dual complex of the union of the balls: the nerve of the balls cut by
/// their power cells, homotopy equivalent to the union. It is the weighted alpha shape at alpha = 0 over CGAL's
/// Regular_triangulation_3 (weights radii^2), classified with the exact
/// predicates and the rule of CGAL's Fixed_alpha_shape_3 (every simplex it
/// calls INTERIOR, REGULAR or SINGULAR is kept), on arrays and in parallel.
/// Indices are into the balls (identical balls: the first of them;
/// hidden balls are in no simplex). Simplices list their vertices ascending,
/// and each list is sorted.
/// @throws InvalidInput for bad balls (see check_balls)
/// @throws DegenerateInput when the centres do not span 3-D (fewer than 4
///         distinct balls, or coplanar centres)
SHAPEQUERY_EXPORT SimplicialComplex dual_shape(const BallsView& balls);

}  // namespace shapequery
