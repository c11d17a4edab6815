#include "shapequery/bounding_cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "detail/cancel.hpp"
#include "detail/geometry.hpp"
#include "detail/hull3.hpp"
#include "detail/min_ball.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"
#include "shapequery/oriented_bounding_box.hpp"

namespace shapequery {

namespace {

using detail::Vec3;

struct Fit {
  Cylinder cylinder;
  double volume = HUGE_VAL;
};

// The exact smallest cylinder with axis direction `a` (unit) around `pts`.
Fit fit(const double* pts, index_t n, const Vec3& a) {
  const Vec3 t = std::abs(a.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = (1.0 / detail::norm(detail::cross(a, t))) * detail::cross(a, t);
  const Vec3 v = detail::cross(a, u);
  std::vector<double> flat(static_cast<std::size_t>(2 * n));
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (index_t i = 0; i < n; ++i) {
    const Vec3 p = detail::position(pts, i);
    flat[2 * i] = detail::dot(u, p);
    flat[2 * i + 1] = detail::dot(v, p);
    const double h = detail::dot(a, p);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const detail::MinBall<2> circle = detail::min_ball<2>(flat.data(), n);
  const Vec3 c = circle.centre[0] * u + circle.centre[1] * v + (0.5 * (lo + hi)) * a;
  Fit f;
  f.cylinder = Cylinder{{c.x, c.y, c.z}, {a.x, a.y, a.z}, circle.radius, hi - lo};
  f.volume = M_PI * circle.radius * circle.radius * (hi - lo);
  return f;
}

Vec3 unit(const Vec3& v) { return (1.0 / detail::norm(v)) * v; }

}  // namespace

Cylinder bounding_cylinder(const PointsView& points, const BoundingCylinderOptions& options) {
  check_points(points, "points", 1);
  if (points.dim != 3) throw InvalidInput("points must have 3 columns");
  if (options.has_axis) {
    const Vec3 a{options.axis[0], options.axis[1], options.axis[2]};
    const double len = detail::norm(a);
    if (!(len > 0) || !std::isfinite(len))
      throw InvalidInput("axis must be a finite, non-zero vector");
    return fit(points.data, points.n, (1.0 / len) * a).cylinder;
  }
  const detail::HullTriangles hull = detail::hull_quickhull(points);
  std::vector<double> pts;
  for (index_t v : hull.vertices)
    for (int c = 0; c < 3; ++c) pts.push_back(points.row(v)[c]);
  const index_t n = static_cast<index_t>(hull.vertices.size());
  const PointsView hv{pts.data(), n, 3};
  std::vector<Vec3> axes;
  for (BoxMethod m : {BoxMethod::pca, BoxMethod::fast}) {
    const OrientedBox box = oriented_bounding_box(hv, {m});
    for (int k = 0; k < 3; ++k) axes.push_back({box.axes[k], box.axes[3 + k], box.axes[6 + k]});
  }
  std::vector<std::pair<double, Vec3>> faces;
  for (const auto& t : hull.faces) {
    const Vec3 a = detail::position(pts.data(), t[0]);
    const Vec3 nrm = detail::cross(detail::position(pts.data(), t[1]) - a,
                                   detail::position(pts.data(), t[2]) - a);
    if (detail::norm(nrm) > 0) faces.emplace_back(detail::norm(nrm), unit(nrm));
  }
  const std::size_t keep = std::min<std::size_t>(32, faces.size());
  std::partial_sort(faces.begin(), faces.begin() + static_cast<std::ptrdiff_t>(keep), faces.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < keep; ++i) axes.push_back(faces[i].second);
  const int spread = 200;  // a Fibonacci half-sphere: the axis has no sign
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < spread; ++i) {
    const double z = 1 - (i + 0.5) / spread, r = std::sqrt(1 - z * z);
    axes.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  std::vector<Fit> fits(axes.size());
  detail::parallel_for(static_cast<index_t>(axes.size()),
                       detail::worker_count(static_cast<index_t>(axes.size()) * n, 1 << 16),
                       [&](int, index_t begin, index_t end) {
                         for (index_t i = begin; i < end; ++i) fits[i] = fit(pts.data(), n, axes[i]);
                       });
  std::vector<std::size_t> order(fits.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fits[a].volume < fits[b].volume; });
  const std::size_t starts = std::min<std::size_t>(3, order.size());
  std::vector<Fit> refined(starts);
  detail::parallel_for(static_cast<index_t>(starts), detail::worker_count(static_cast<index_t>(starts), 1),
                       [&](int, index_t begin, index_t end) {
    for (index_t s = begin; s < end; ++s) {
      Fit best = fits[order[s]];
      // At most `moves_per_step` moves per step size: an end that depends only on progress
      // never came on the box's needles (oriented_bounding_box.cpp, refine), so bound it.
      constexpr int moves_per_step = 100;
      const detail::CancelPoll cancel;
      for (double step = 0.05; step > 1e-7; step *= 0.5) {
        bool improved = true;
        for (int move = 0; improved && move < moves_per_step; ++move) {
          cancel.poll();
          improved = false;
          const Vec3 a{best.cylinder.axis[0], best.cylinder.axis[1], best.cylinder.axis[2]};
          const Vec3 t = std::abs(a.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
          const Vec3 u = unit(detail::cross(a, t)), v = detail::cross(a, u);
          for (const Vec3& d : {u, -1.0 * u, v, -1.0 * v}) {
            const Fit f = fit(pts.data(), n, unit(a + step * d));
            if (f.volume < best.volume * (1 - 1e-15)) {
              best = f;
              improved = true;
              break;
            }
          }
        }
      }
      refined[s] = best;
    }
  });
  return std::min_element(refined.begin(), refined.end(),
                          [](const Fit& a, const Fit& b) { return a.volume < b.volume; })
      ->cylinder;
}

}  // namespace shapequery
