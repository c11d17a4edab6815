// detail/regular_traits.hpp: the weighted alpha test's predicates on
// Quotient<Mpzf> give Epick's exact signs (Gmpq, an independent exact number
// type), on balls that pass through one point -- exactly, so that every
// floating-point filter fails, and after rounding, so that most do.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "detail/regular_traits.hpp"

using shapequery::detail::Kernel;
using shapequery::detail::RegularTraits;
using WP = Kernel::Weighted_point_3;
using P = Kernel::Point_3;

namespace {

/// Groups of four balls with centres in general position, each through its
/// group's point s.
std::vector<WP> balls_through_points(int groups, bool exact, unsigned seed) {
  // Integer offsets of integer length (|d|^2 a square): the weight is exact.
  const int offsets[][3] = {{1, 2, 2}, {2, 3, 6}, {1, 4, 8}, {4, 4, 7}, {2, 6, 9}, {6, 6, 7},
                            {2, 1, 2}, {3, 6, 2}, {8, 1, 4}, {7, 4, 4}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), near(-1e-3, 1e-3);
  std::uniform_int_distribution<int> pick(0, 9), coordinate(-50, 50), sign(0, 1);
  std::vector<WP> out;
  for (int g = 0; g < groups; ++g) {
    double s[3];
    for (double& x : s) x = exact ? double(coordinate(rng)) : near(rng);
    WP group[4];
    do {
      for (WP& ball : group) {
        const int* o = offsets[pick(rng)];
        double c[3], w = 0;  // c - s and w exact with integer offsets, rounded otherwise
        for (int i = 0; i < 3; ++i) {
          c[i] = s[i] + (exact ? o[i] * (sign(rng) ? 1 : -1) : u(rng));
          w += (c[i] - s[i]) * (c[i] - s[i]);
        }
        ball = WP(P(c[0], c[1], c[2]), w);
      }
    } while (CGAL::coplanar(group[0].point(), group[1].point(), group[2].point(),
                            group[3].point()));
    out.insert(out.end(), group, group + 4);
  }
  return out;
}

}  // namespace

TEST_CASE("regular traits: the alpha test's signs are Epick's on balls through one point",
          "[regular_traits]") {
  const Kernel epick;
  const RegularTraits ours;
  const auto epick_radius = epick.compare_weighted_squared_radius_3_object();
  const auto our_radius = ours.compare_weighted_squared_radius_3_object();
  const auto epick_side = epick.power_side_of_bounded_power_sphere_3_object();
  const auto our_side = ours.power_side_of_bounded_power_sphere_3_object();
  for (const bool exact : {true, false}) {
    const int groups = 3000;
    const std::vector<WP> b = balls_through_points(groups, exact, exact ? 1 : 2);
    for (int g = 0; g < groups; ++g) {
      const WP* q = &b[4 * g];
      const auto four = our_radius(q[0], q[1], q[2], q[3], 0.0);
      REQUIRE(four == epick_radius(q[0], q[1], q[2], q[3], 0.0));
      // With exact weights the point ball at s is orthogonal to all four: it is
      // their orthogonal sphere, of squared radius 0.
      if (exact) CHECK(four == CGAL::EQUAL);
      for (const double alpha : {0.0, 0.5, -0.5}) {
        REQUIRE(our_radius(q[0], q[1], q[2], alpha) == epick_radius(q[0], q[1], q[2], alpha));
        REQUIRE(our_radius(q[0], q[1], alpha) == epick_radius(q[0], q[1], alpha));
        REQUIRE(our_radius(q[0], alpha) == epick_radius(q[0], alpha));
      }
      REQUIRE(our_side(q[0], q[1], q[2], q[3]) == epick_side(q[0], q[1], q[2], q[3]));
      REQUIRE(our_side(q[0], q[1], q[3]) == epick_side(q[0], q[1], q[3]));
      REQUIRE(our_side(q[1], q[2]) == epick_side(q[1], q[2]));
    }
  }
}
