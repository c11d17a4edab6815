#include "shapequery/union_volume.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "detail/ball_neighbours.hpp"
#include "detail/ball_tree.hpp"
#include "detail/convex_clip.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"
#include "shapequery/regular_triangulation.hpp"

namespace shapequery {

namespace {

using detail::V3;
constexpr double pi = 3.14159265358979323846;

/// (1/|h|) asin(|h| sin(phi) / sqrt(h^2 + D^2)): the antiderivative of
/// cos(phi) / sqrt(h^2 + D^2 - h^2 sin^2(phi)), continuous as h -> 0.
double asin_term(double h, double D, double phi) {
  const double a = std::sqrt(h * h + D * D);
  const double s = std::sin(phi) / a;
  const double ah = std::abs(h);
  if (ah * std::abs(s) < 1e-8) return s * (1 + (ah * s) * (ah * s) / 6);
  return std::asin(std::clamp(ah * s, -1.0, 1.0)) / ah;
}

/// The antiderivative in phi of G(D / cos(phi)), where G(t) = integral over
/// the disc of radius t about the foot point of min(1, r^3 / rho^3) s ds and
/// rho^2 = h^2 + s^2; phi in [-pi/2, pi/2] is the angle about the foot point
/// measured from the perpendicular to an edge at distance D > 0.
double antiderivative(double h, double r, double D, double phi) {
  const double ah = std::abs(h);
  if (ah >= r) {
    if (ah == 0) return 0;  // r == 0
    return r * r * r * (phi / ah - asin_term(h, D, phi));
  }
  const double rp2 = r * r - h * h;  // squared radius of the plane's disc in the ball
  const auto outer = [&](double f) {
    return (0.5 * rp2 + r * r) * f - r * r * r * asin_term(h, D, f);
  };
  if (D * D >= rp2) return outer(phi);
  const double star = std::acos(D / std::sqrt(rp2));
  const auto inner = [&](double f) { return 0.5 * D * D * std::tan(f); };
  if (phi > star) return inner(star) + outer(phi) - outer(star);
  if (phi < -star) return inner(-star) + outer(phi) - outer(-star);
  return inner(phi);
}

/// vol(ball(0, r) ∩ p) for a convex polyhedron p: by the divergence theorem
/// about the centre, the sum over faces at signed distance h of
/// (h / 3) * integral over the face of min(1, r^3 / rho^3), each face split
/// into triangles about the foot point of the centre.
/// Faces tagged k >= 0 lie on planes[k] (their exact normal and offset: a
/// face that rounding left with almost no area would have a meaningless
/// Newell normal); faces tagged -1 are the cube's.
double ball_polytope_volume(const detail::Poly& p, double r,
                            const std::vector<detail::Plane>& planes) {
  if (p.empty) return 0;
  double total = 0;
  for (std::size_t f = 0; f < p.tags.size(); ++f) {
    const int first = p.loop_offsets[f], k = p.loop_offsets[f + 1] - first;
    V3 n;
    double h;
    if (p.tags[f] >= 0) {
      n = planes[static_cast<std::size_t>(p.tags[f])].n;
      h = planes[static_cast<std::size_t>(p.tags[f])].c;
    } else {
      // Newell's normal: outward for loops counter-clockwise seen from outside.
      n = V3{0, 0, 0};
      for (int e = 0; e < k; ++e) {
        const V3& a = p.v[p.loop[first + e]];
        const V3& b = p.v[p.loop[first + (e + 1) % k]];
        n = detail::add(n, detail::cross(a, b));
      }
      const double len = std::sqrt(detail::dot(n, n));
      if (!(len > 1e-12 * r * r)) continue;  // no area: contributes < 1e-12 r^3
      n = detail::scale(n, 1 / len);
      h = 0;
      for (int e = 0; e < k; ++e) h += detail::dot(n, p.v[p.loop[first + e]]);
      h /= k;
    }
    const V3 foot = detail::scale(n, h);
    double integral = 0;
    for (int e = 0; e < k; ++e) {
      const V3 a = detail::sub(p.v[p.loop[first + e]], foot);
      const V3 b = detail::sub(p.v[p.loop[first + (e + 1) % k]], foot);
      const V3 edge = detail::sub(b, a);
      const double el = std::sqrt(detail::dot(edge, edge));
      if (!(el > 0)) continue;
      const V3 u = detail::scale(edge, 1 / el);
      const double xa = detail::dot(a, u), xb = detail::dot(b, u);
      const V3 perp = detail::sub(a, detail::scale(u, xa));
      const double D = std::sqrt(detail::dot(perp, perp));
      if (!(D > 1e-300)) continue;
      const double orient = detail::dot(n, detail::cross(a, b));
      if (orient == 0) continue;
      const double pa = std::atan2(xa, D), pb = std::atan2(xb, D);
      const double part = antiderivative(h, r, D, std::max(pa, pb)) -
                          antiderivative(h, r, D, std::min(pa, pb));
      integral += orient > 0 ? part : -part;
    }
    total += h / 3 * integral;
  }
  return std::max(total, 0.0);
}

/// vol(ball i ∩ power cell i): the cube around the ball cut by the power
/// planes of the neighbours that cross the ball, in coordinates centred on it.
double cell_volume(const PointsView& centers, const double* radii, index_t i,
                   const index_t* nb, index_t count, detail::Clipper& clipper,
                   detail::Poly& poly, std::vector<detail::Plane>& planes) {
  planes.clear();
  const double r = radii[i];
  if (r == 0) return 0;
  const double* ci = centers.row(i);
  bool cut = false;
  for (index_t k = 0; k < count; ++k) {
    const index_t j = nb[k];
    const double* cj = centers.row(j);
    const V3 d{cj[0] - ci[0], cj[1] - ci[1], cj[2] - ci[2]};
    const double dist = std::sqrt(detail::dot(d, d));
    const double dw = r * r - radii[j] * radii[j];
    if (dist == 0) {
      // Same centre: the larger ball takes it all; identical ones, the first.
      if (dw < 0 || (dw == 0 && j < i)) return 0;
      continue;
    }
    // Power plane: y . u <= s, with y = x - c_i.
    const double s = (dist * dist + dw) / (2 * dist);
    if (s >= r) continue;
    if (s <= -r) return 0;
    if (!cut) {
      poly = detail::box_poly(3, V3{-r, -r, -r}, V3{r, r, r});
      cut = true;
    }
    planes.push_back({detail::scale(d, 1 / dist), s, static_cast<index_t>(planes.size())});
    clipper.clip(poly, planes.back(), 1e-14 * r);
    if (poly.empty) return 0;
  }
  if (!cut) return 4.0 / 3.0 * pi * r * r * r;
  return std::min(ball_polytope_volume(poly, r, planes), 4.0 / 3.0 * pi * r * r * r);
}

UnionVolume exact_volume(const PointsView& centers, const double* radii, int threads) {
  const index_t n = centers.n;
  const detail::BallNeighbours nb = detail::ball_neighbours(centers, radii, threads);
  UnionVolume out;
  out.ball_volumes.assign(static_cast<std::size_t>(n), 0.0);
  detail::parallel_for(n, detail::worker_count(n, 4096), [&](int, index_t begin, index_t end) {
    detail::Clipper clipper;
    detail::Poly poly;
    std::vector<detail::Plane> planes;
    const detail::CancelPoll cancel;
    for (index_t i = begin; i < end; ++i) {
      cancel.every<64>(i - begin);
      if (nb.keep[i])
        out.ball_volumes[i] = cell_volume(centers, radii, i, nb.list.data() + nb.offsets[i],
                                          nb.offsets[i + 1] - nb.offsets[i], clipper, poly,
                                          planes);
    }
  });
  double sum = 0;
  for (double v : out.ball_volumes) sum += v;
  out.volume = sum;
  return out;
}

UnionVolume monte_carlo_volume(const PointsView& centers, const double* radii,
                               const UnionVolumeOptions& options) {
  const index_t n = centers.n;
  UnionVolume out;
  std::vector<double> cumulative(static_cast<std::size_t>(n));
  double total = 0;
  for (index_t i = 0; i < n; ++i) {
    total += 4.0 / 3.0 * pi * radii[i] * radii[i] * radii[i];
    cumulative[i] = total;
  }
  if (!(total > 0)) return out;
  const detail::BallTree tree(centers, radii);
  // Blocks of samples with generators of their own (seeded by the seed and the
  // block number), summed in block order: the estimate does not depend on
  // the number of threads.
  constexpr index_t block = index_t{1} << 15;
  const index_t n_blocks = (options.samples + block - 1) / block;
  std::vector<double> sums(static_cast<std::size_t>(2 * n_blocks), 0.0);
  detail::parallel_for(n_blocks, detail::worker_count(options.samples, block),
                       [&](int, index_t first, index_t last) {
    const detail::CancelPoll cancel;
    for (index_t b = first; b < last; ++b) {
      std::seed_seq seq{static_cast<std::uint32_t>(options.seed),
                        static_cast<std::uint32_t>(options.seed >> 32),
                        static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32)};
      std::mt19937_64 rng(seq);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      std::normal_distribution<double> normal(0.0, 1.0);
      double s1 = 0, s2 = 0;
      const index_t count = std::min(block, options.samples - b * block);
      for (index_t k = 0; k < count; ++k) {
        cancel.every<4096>(k);
        const double pick = unit(rng) * total;
        const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
        const index_t i = std::min<index_t>(it - cumulative.begin(), n - 1);
        V3 g{normal(rng), normal(rng), normal(rng)};
        const double gl = std::sqrt(detail::dot(g, g));
        const double rho = radii[i] * std::cbrt(unit(rng)) / (gl > 0 ? gl : 1);
        const double* c = centers.row(i);
        const double x[3] = {c[0] + rho * g[0], c[1] + rho * g[1], c[2] + rho * g[2]};
        index_t cover = 0;
        tree.visit_range(x, -std::numeric_limits<double>::infinity(), 0.0,
                         [&](index_t, double) {
                           ++cover;
                           return true;
                         });
        const double y = 1.0 / static_cast<double>(std::max<index_t>(cover, 1));
        s1 += y;
        s2 += y * y;
      }
      sums[2 * b] = s1;
      sums[2 * b + 1] = s2;
    }
  });
  double s1 = 0, s2 = 0;
  for (index_t b = 0; b < n_blocks; ++b) {
    s1 += sums[2 * b];
    s2 += sums[2 * b + 1];
  }
  const double m = static_cast<double>(options.samples);
  const double mean = s1 / m;
  const double var = std::max(0.0, (s2 / m - mean * mean) * m / (m - 1));
  out.volume = total * mean;
  out.standard_error = total * std::sqrt(var / m);
  return out;
}

}  // namespace

namespace detail {

BallNeighbours ball_neighbours(const PointsView& centers, const double* radii, int threads) {
  const index_t n = centers.n;
  std::vector<double> weights(static_cast<std::size_t>(n));
  for (index_t i = 0; i < n; ++i) weights[i] = radii[i] * radii[i];
  BallNeighbours out;
  std::vector<char>& keep = out.keep;
  out.offsets.assign(static_cast<std::size_t>(n + 1), 0);
  keep.assign(static_cast<std::size_t>(n), 1);
  Triangulation t;
  bool triangulated = false;
  if (n >= 4) {
    try {
      t = regular_triangulation(centers, weights_view(weights.data(), n), DelaunayOptions{threads});
      triangulated = true;
    } catch (const DegenerateInput&) {
    }
  }
  if (triangulated) {
    for (index_t i = 0; i < n; ++i) keep[i] = t.vertex_map[i] == i;
    // Every edge of every tetrahedron, both ways, then deduplicated per ball.
    std::vector<index_t> count(static_cast<std::size_t>(n), 0);
    const index_t nt = t.n_simplices();
    for (index_t s = 0; s < nt; ++s)
      for (int a = 0; a < 4; ++a) count[t.simplices[4 * s + a]] += 3;
    for (index_t i = 0; i < n; ++i) out.offsets[i + 1] = out.offsets[i] + count[i];
    out.list.resize(static_cast<std::size_t>(out.offsets[n]));
    std::vector<index_t> fill(out.offsets.begin(), out.offsets.end() - 1);
    for (index_t s = 0; s < nt; ++s)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          if (a != b) out.list[fill[t.simplices[4 * s + a]]++] = t.simplices[4 * s + b];
    // Deduplicate in place, compacting.
    index_t w = 0;
    for (index_t i = 0; i < n; ++i) {
      auto first = out.list.begin() + out.offsets[i], last = out.list.begin() + out.offsets[i + 1];
      std::sort(first, last);
      const auto end = std::unique(first, last);
      out.offsets[i] = w;
      for (auto it = first; it != end; ++it) out.list[w++] = *it;
    }
    out.offsets[n] = w;
    out.list.resize(static_cast<std::size_t>(w));
    return out;
  }
  // Degenerate centres: the balls that meet ball i (only they can cut it).
  const BallTree tree(centers, radii);
  std::vector<std::vector<index_t>> lists(static_cast<std::size_t>(n));
  const CancelPoll cancel;
  for (index_t i = 0; i < n; ++i) {
    cancel.every(i);
    tree.visit_range(centers.row(i), -std::numeric_limits<double>::infinity(), radii[i],
                     [&](index_t j, double) {
                       if (j != i) lists[i].push_back(j);
                       return true;
                     });
    std::sort(lists[i].begin(), lists[i].end());
    out.offsets[i + 1] = out.offsets[i] + static_cast<index_t>(lists[i].size());
  }
  for (auto& l : lists) out.list.insert(out.list.end(), l.begin(), l.end());
  return out;
}

}  // namespace detail

UnionVolume union_volume(const BallsView& balls, const UnionVolumeOptions& options) {
  check_balls(balls);
  const PointsView& centers = balls.centers;
  const double* radii = balls.radii.data;
  if (options.method == UnionVolumeMethod::monte_carlo) {
    if (options.samples < 2)
      throw InvalidInput("samples must be >= 2, got " + std::to_string(options.samples));
    return monte_carlo_volume(centers, radii, options);
  }
  if (centers.n == 0) return {};
  return exact_volume(centers, radii, options.threads);
}

}  // namespace shapequery
