// The geometric traits of the 3-D regular triangulations: Epick, with the two
// predicates of the weighted alpha test (dual_shape.cpp) on a cheaper exact
// fallback. Epick evaluates them, when its floating-point filters fail, on
// Gmpq rationals, which allocate and reduce by a gcd at every operation; on
// the poles of a sample the filters fail often, since every polar ball of a
// sample passes through it (degenerate by construction). Here the fallback is
// CGAL's Quotient<Mpzf>: fractions of Mpzf (exact floats with inline storage
// for small sizes) that are never reduced. Same exact signs, so the same
// answers; the filters in front are Epick's (the static filter of
// Compare_weighted_squared_radius_3, then interval arithmetic).
#pragma once

#include "detail/kernel.hpp"  // first: the static filter below needs Epick's headers

#include <CGAL/Cartesian_converter.h>
#include <CGAL/determinant.h>
#include <CGAL/Filtered_kernel/internal/Static_filters/Compare_weighted_squared_radius_3.h>
#include <CGAL/Filtered_predicate.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Quotient.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_structural_filtering_traits.h>

namespace shapequery::detail {

namespace regular_traits {

using ExactKernel = CGAL::Simple_cartesian<CGAL::Quotient<CGAL::Mpzf>>;
using IntervalKernel = CGAL::Simple_cartesian<CGAL::Interval_nt_advanced>;
using ToExact = CGAL::Cartesian_converter<Kernel, ExactKernel>;
using ToInterval = CGAL::Cartesian_converter<Kernel, IntervalKernel>;

template <template <class> class Predicate>
using Filtered = CGAL::Filtered_predicate<Predicate<ExactKernel>, Predicate<IntervalKernel>,
                                          ToExact, ToInterval>;

/// What Epick's static filter of the weighted radius test needs from its base:
/// the types, and the predicate it falls back to.
struct FilterBase : Kernel {
  using Compare_weighted_squared_radius_3 =
      Filtered<CGAL::CommonKernelFunctors::Compare_weighted_squared_radius_3>;
};

}  // namespace regular_traits

struct RegularTraits : Kernel {
  using Compare_weighted_squared_radius_3 =
      CGAL::internal::Static_filters_predicates::Compare_weighted_squared_radius_3<
          regular_traits::FilterBase>;
  using Power_side_of_bounded_power_sphere_3 =
      regular_traits::Filtered<CGAL::CommonKernelFunctors::Power_side_of_bounded_power_sphere_3>;

  Compare_weighted_squared_radius_3 compare_weighted_squared_radius_3_object() const {
    return {};
  }
  Power_side_of_bounded_power_sphere_3 power_side_of_bounded_power_sphere_3_object() const {
    return {};
  }
};

}  // namespace shapequery::detail

namespace CGAL {
// The triangulation's structural filtering (an inexact walk before the exact
// one), on for Epick: on for the traits derived from it too (without it the
// walks differ, and with them the container's cell order).
template <>
struct Triangulation_structural_filtering_traits<shapequery::detail::RegularTraits> {
  using Use_structural_filtering_tag = Tag_true;
};
}  // namespace CGAL
