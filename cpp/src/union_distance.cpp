#include "shapequery/union_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "detail/ball_neighbours.hpp"
#include "detail/ball_tree.hpp"
#include "detail/convex_clip.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"
#include "shapequery/union_volume.hpp"

namespace shapequery {

namespace {

using detail::V3;

V3 row(const PointsView& p, index_t i) {
  const double* r = p.row(i);
  return {r[0], r[1], r[2]};
}

double norm(const V3& a) { return std::sqrt(detail::dot(a, a)); }

/// Any unit vector perpendicular to u (unit).
V3 perpendicular(const V3& u) {
  const V3 axis = std::abs(u[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  const V3 p = detail::cross(u, axis);
  return detail::scale(p, 1 / norm(p));
}

/// The unit vector from a circle's centre (axis `u`, unit) towards the
/// circle point nearest to a point at offset w from that centre. On the axis
/// every circle point is equally near: then, and when w's part across the axis
/// is rounding noise (w nearly along the axis, so w - (w.u)u has lost all its
/// digits and points anywhere, off the circle's plane), any unit vector across
/// the axis is as good; the result is across the axis to rounding, so the
/// point it gives is on the circle.
V3 radial(const V3& w, const V3& u) {
  const V3 across = detail::sub(w, detail::scale(u, detail::dot(w, u)));
  const double len = norm(across);
  if (!(len >= std::numeric_limits<double>::min())) return perpendicular(u);  // 1 / len: inf
  V3 dir = detail::scale(across, 1 / len);
  dir = detail::sub(dir, detail::scale(u, detail::dot(dir, u)));  // drop the noise along u
  const double dl = norm(dir);
  return dl > 0.5 ? detail::scale(dir, 1 / dl) : perpendicular(u);
}

/// The union's balls, a tree over them, their power-cell neighbours and the
/// tolerance on power differences. The union's boundary is the union over the
/// balls of sphere i inside power cell i (a point of sphere i is on the
/// boundary iff it is strictly inside no other ball iff its power to every
/// other ball is >= 0 = its power to ball i), so a candidate boundary point
/// is tested against the neighbours of its ball only.
struct Union {
  /// The point of the circle of spheres i, j nearest to a query.
  struct Circle {
    double distance;
    index_t i, j;
    V3 point;
  };

  const PointsView& centers;
  const double* radii;
  detail::BallTree tree;
  detail::BallNeighbours nb;
  double tol;
  std::size_t kept = 0;  // the balls with a power cell

  Union(const PointsView& c, const double* r)
      : centers(c), radii(r), tree(c, r), nb(detail::ball_neighbours(c, r, 0)) {
    double scale = 0;
    for (index_t i = 0; i < c.n; ++i) {
      kept += nb.keep[i] ? 1 : 0;
      scale = std::max(scale, r[i]);
      for (int d = 0; d < 3; ++d) scale = std::max(scale, std::abs(c.row(i)[d]));
    }
    tol = 1e-10 * scale * scale;
  }

  double power(index_t j, const V3& p) const {
    const V3 d = detail::sub(p, row(centers, j));
    return detail::dot(d, d) - radii[j] * radii[j];
  }

  /// True when p (a point of sphere i, and of spheres a and b if given) is in
  /// power cell i: on the union's boundary.
  bool on_boundary(const V3& p, index_t i, index_t a = -1, index_t b = -1) const {
    if (!nb.keep[i]) return false;
    const double own = power(i, p);
    for (index_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) {
      const index_t j = nb.list[k];
      if (j != a && j != b && power(j, p) < own - tol) return false;
    }
    return true;
  }

  /// The circle where spheres i and j meet (centre m, unit axis u, radius
  /// rho); false when they do not cross.
  bool circle(index_t i, index_t j, V3& m, V3& u, double& rho) const {
    const V3 ci = row(centers, i);
    const V3 d = detail::sub(row(centers, j), ci);
    const double dist = norm(d);
    const double ri = radii[i], rj = radii[j];
    if (!(dist > std::abs(ri - rj) && dist < ri + rj)) return false;
    u = detail::scale(d, 1 / dist);
    const double along = (dist * dist + ri * ri - rj * rj) / (2 * dist);
    rho = std::sqrt(std::max(0.0, ri * ri - along * along));
    m = detail::add(ci, detail::scale(u, along));
    return true;
  }

  /// Exact distance from x (inside the union, deepest ball depth `depth` > 0)
  /// to the union's boundary: the nearest point of sphere i in its power cell,
  /// over the balls i whose spheres pass within reach; on a patch that misses
  /// the sphere's nearest point, the nearest point is on a circle with a
  /// neighbour, or, off that circle's arcs, a point where a third sphere
  /// crosses it. `near` and `circles` are scratch.
  double inside_distance(const V3& x, double depth, std::vector<std::pair<index_t, double>>& near,
                         std::vector<Circle>& circles) const {
    double reach = 4 * depth;
    for (;;) {
      near.clear();
      tree.visit_range(x.data(), -reach, reach, [&](index_t i, double g) {
        if (nb.keep[i]) near.emplace_back(i, std::abs(g));
        return true;
      });
      std::sort(near.begin(), near.end(),
                [](const auto& p, const auto& q) { return p.second < q.second; });
      // Candidates beyond reach are not trusted (a nearer point may be on a
      // sphere not in `near`): start the bound there, unless every ball is in
      // `near` (the nearest boundary point can be beyond any multiple of the
      // depth: the centre of a thin lens whose crease circle is covered).
      const bool every_ball = near.size() == kept;
      const double inf = std::numeric_limits<double>::infinity();
      double best = every_ball ? inf : std::nextafter(reach, inf);
      bool found = false;
      circles.clear();
      for (const auto& [i, g] : near) {
        if (g >= best) break;
        const V3 c = row(centers, i);
        const V3 v = detail::sub(x, c);
        const double len = norm(v);
        // x = c: every point of sphere i is r_i away (1 / len would be inf for a
        // subnormal len; then any direction is within len of the nearest)
        const V3 u = len >= std::numeric_limits<double>::min() ? detail::scale(v, 1 / len)
                                                                : V3{1, 0, 0};
        if (on_boundary(detail::add(c, detail::scale(u, radii[i])), i)) {
          best = g;
          found = true;
          break;
        }
        // The patch misses the nearest point: its circles with the neighbours.
        for (index_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) {
          const index_t j = nb.list[k];
          V3 m, axis;
          double rho;
          if (!circle(i, j, m, axis, rho)) continue;
          const V3 p = detail::add(m, detail::scale(radial(detail::sub(x, m), axis), rho));
          circles.push_back({norm(detail::sub(p, x)), i, j, p});
        }
      }
      // Nearest circles first: the first whose nearest point is on the
      // boundary ends the search, after the triple points of the nearer ones.
      std::sort(circles.begin(), circles.end(),
                [](const Circle& p, const Circle& q) { return p.distance < q.distance; });
      for (const auto& c : circles) {
        if (c.distance >= best) break;
        const index_t i = c.i, j = c.j;
        if (on_boundary(c.point, i, j)) {
          best = c.distance;
          found = true;
          break;
        }
        const V3 ci = row(centers, i);
        const V3 d = detail::sub(row(centers, j), ci);
        const double ri = radii[i], rj = radii[j];
        // The arcs of the circle end where it crosses the power plane of a
        // ball that neighbours both i and j: the other two spheres' point.
        index_t kj = nb.offsets[j];
        for (index_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) {
          const index_t l = nb.list[k];
          while (kj < nb.offsets[j + 1] && nb.list[kj] < l) ++kj;
          if (kj == nb.offsets[j + 1]) break;
          if (nb.list[kj] != l) continue;
          const V3 db = detail::sub(row(centers, l), ci);
          const double rl = radii[l];
          // The point is on sphere l: no nearer than it.
          if (std::abs(norm(detail::sub(x, row(centers, l))) - rl) >= best) continue;
          const V3 nrm = detail::cross(d, db);
          const double nn = detail::dot(nrm, nrm);
          if (!(nn > 0)) continue;
          // y = alpha d + beta db with 2 d.y = |d|^2 + ri^2 - rj^2, 2 db.y = |db|^2 + ri^2 - rl^2.
          const double g11 = detail::dot(d, d), g12 = detail::dot(d, db), g22 = detail::dot(db, db);
          const double e1 = 0.5 * (g11 + ri * ri - rj * rj);
          const double e2 = 0.5 * (g22 + ri * ri - rl * rl);
          const double det = g11 * g22 - g12 * g12;
          if (!(det > 0)) continue;
          const double alpha = (e1 * g22 - e2 * g12) / det, beta = (e2 * g11 - e1 * g12) / det;
          const V3 y0 = detail::add(detail::scale(d, alpha), detail::scale(db, beta));
          const double t2 = (ri * ri - detail::dot(y0, y0)) / nn;
          if (t2 < 0) continue;
          const double t = std::sqrt(t2);
          for (double sign : {-1.0, 1.0}) {
            const V3 q = detail::add(ci, detail::add(y0, detail::scale(nrm, sign * t)));
            const double qd = norm(detail::sub(q, x));
            if (qd < best && on_boundary(q, i, j, l)) {
              best = qd;
              found = true;
            }
          }
        }
      }
      if (found) return best;
      if (every_ball || !std::isfinite(reach))
        return depth;  // unreachable in exact arithmetic: the deepest ball's depth
      reach *= 2;
    }
  }
};

}  // namespace

std::vector<double> union_distance(const BallsView& balls, const PointsView& points) {
  check_balls(balls);
  const PointsView& centers = balls.centers;
  const double* radii = balls.radii.data;
  check_points(points, "points");
  if (points.dim != 3)
    throw InvalidInput("points must have 3 columns, got " + std::to_string(points.dim));
  std::vector<double> out(static_cast<std::size_t>(points.n),
                          std::numeric_limits<double>::infinity());
  if (centers.n == 0) return out;
  const Union u(centers, radii);
  detail::parallel_for(points.n, detail::worker_count(points.n, 1024),
                       [&](int, index_t begin, index_t end) {
                         std::vector<std::pair<index_t, double>> near;
                         std::vector<Union::Circle> circles;
                         for (index_t q = begin; q < end; ++q) {
                           const V3 x = row(points, q);
                           const double g = u.tree.nearest(x.data()).second;
                           out[q] = g >= 0 ? g : -u.inside_distance(x, -g, near, circles);
                         }
                       });
  return out;
}

UnionBoundaryDistance union_boundary_distance(const BallsView& balls, const PointsView& samples,
                                              const UnionBoundaryDistanceOptions& options) {
  check_balls(balls);
  const PointsView& centers = balls.centers;
  const double* radii = balls.radii.data;
  check_points(samples, "samples", 1);
  if (samples.dim != 3)
    throw InvalidInput("samples must have 3 columns, got " + std::to_string(samples.dim));
  if (options.per_ball < 1)
    throw InvalidInput("per_ball must be >= 1, got " + std::to_string(options.per_ball));
  const index_t n = centers.n, per = options.per_ball;
  // Directions first, sequentially (the points do not depend on the threads).
  std::vector<double> dirs(static_cast<std::size_t>(3 * n * per));
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t k = 0; k < dirs.size(); k += 3) {
    double len = 0;
    while (!(len > 1e-12)) {
      for (int d = 0; d < 3; ++d) dirs[k + d] = normal(rng);
      len = std::sqrt(dirs[k] * dirs[k] + dirs[k + 1] * dirs[k + 1] + dirs[k + 2] * dirs[k + 2]);
    }
    for (int d = 0; d < 3; ++d) dirs[k + d] /= len;
  }
  const Union u(centers, radii);
  const detail::BallTree sample_tree(samples, nullptr);
  const index_t total = n * per;
  std::vector<double> dist(static_cast<std::size_t>(total), -1.0);
  detail::parallel_for(total, detail::worker_count(total, 4096), [&](int, index_t begin, index_t end) {
    for (index_t k = begin; k < end; ++k) {
      const index_t i = k / per;
      const double* c = centers.row(i);
      const V3 p{c[0] + radii[i] * dirs[3 * k], c[1] + radii[i] * dirs[3 * k + 1],
                 c[2] + radii[i] * dirs[3 * k + 2]};
      if (u.on_boundary(p, i)) dist[k] = sample_tree.nearest(p.data()).second;
    }
  });
  UnionBoundaryDistance out;
  double sum = 0;
  index_t kept = 0;
  for (index_t k = 0; k < total; ++k)
    if (dist[k] >= 0) ++kept;
  out.points = Matrix<double, 3>(kept);
  out.ball.reserve(static_cast<std::size_t>(kept));
  out.distances.reserve(static_cast<std::size_t>(kept));
  index_t w = 0;
  for (index_t k = 0; k < total; ++k) {
    if (dist[k] < 0) continue;
    const index_t i = k / per;
    const double* c = centers.row(i);
    for (int d = 0; d < 3; ++d) out.points(w, d) = c[d] + radii[i] * dirs[3 * k + d];
    out.ball.push_back(i);
    out.distances.push_back(dist[k]);
    out.max = std::max(out.max, dist[k]);
    sum += dist[k];
    ++w;
  }
  out.mean = kept ? sum / static_cast<double>(kept) : 0.0;
  return out;
}

}  // namespace shapequery
