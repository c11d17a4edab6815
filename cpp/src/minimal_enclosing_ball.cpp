#include "shapequery/minimal_enclosing_ball.hpp"

#include <CGAL/Min_sphere_of_spheres_d.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/min_ball.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

namespace {

// Min_sphere_of_spheres_d traits over the caller's arrays: a sphere is an index,
// so the support comes back as input indices.
struct IndexedBalls {
  using FT = double;
  using Sphere = index_t;
  using Cartesian_const_iterator = const double*;
  using Use_square_roots = CGAL::Tag_true;
  using Algorithm = CGAL::Farthest_first_heuristic;
  static const int D = 3;
  const double* centers;
  const double* radii;
  const FT& radius(const Sphere& s) const { return radii[s]; }
  Cartesian_const_iterator center_cartesian_begin(const Sphere& s) const { return centers + 3 * s; }
};

}  // namespace

Ball minimal_enclosing_ball(const PointsView& points) {
  check_points(points, "points", 1);
  if (points.dim != 3) throw InvalidInput("points must have 3 columns");
  const detail::MinBall<3> b = detail::min_ball<3>(points.data, points.n);
  return Ball{b.centre, b.radius, b.support};
}

Ball minimal_enclosing_ball(const BallsView& balls) {
  check_points(balls.centers, "centers", 1);
  check_balls(balls);
  const PointsView& centers = balls.centers;
  const double* radii = balls.radii.data;
  std::vector<index_t> ids(static_cast<std::size_t>(centers.n));
  for (index_t i = 0; i < centers.n; ++i) ids[i] = i;
  CGAL::Min_sphere_of_spheres_d<IndexedBalls> ms(ids.begin(), ids.end(),
                                                 IndexedBalls{centers.data, radii});
  Ball out;
  auto c = ms.center_cartesian_begin();
  for (int k = 0; k < 3; ++k, ++c) out.center[k] = *c;
  out.radius = ms.radius();
  for (auto s = ms.support_begin(); s != ms.support_end(); ++s) out.support.push_back(*s);
  std::sort(out.support.begin(), out.support.end());
  // Double arithmetic: grow the radius to cover every ball exactly as evaluated here.
  for (index_t i = 0; i < centers.n; ++i) {
    const double* p = centers.row(i);
    const double d = std::sqrt((p[0] - out.center[0]) * (p[0] - out.center[0]) +
                               (p[1] - out.center[1]) * (p[1] - out.center[1]) +
                               (p[2] - out.center[2]) * (p[2] - out.center[2]));
    out.radius = std::max(out.radius, d + radii[i]);
  }
  return out;
}

}  // namespace shapequery
