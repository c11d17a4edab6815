// The CGAL kernel, picked once for the whole library. Epick (exact predicates,
// inexact constructions): every decision the queries take from CGAL is a
// predicate on input points (orientation, in-sphere, power tests, ray-triangle
// crossings), which Epick evaluates exactly behind its floating-point filters;
// none of them asks CGAL to construct a point that a later predicate reads,
// so none needs Epeck's exact constructions (the power vertices that need more
// than double precision get it from detail/power_vertex.hpp, not from CGAL).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace shapequery::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

}  // namespace shapequery::detail
