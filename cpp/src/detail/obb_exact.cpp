// The exact minimum-volume box (O'Rourke 1985: a minimal box has two adjacent
// faces each flush with a hull edge). For every pair of hull edges (e1, e2) the
// boxes with e1 on a face of normal n1 (on e1's Gauss arc) and e2 on an adjacent
// face of normal n2 = +-n1 x e2 (on e2's Gauss arc) form a one-parameter family;
// the parameter is x with n1 ~ a + x b. Between the breakpoints where a vertex
// supporting -n1, -n2, +-n3 changes, the volume is P(x) / D(x) with polynomials
// of degree 4 (P' D - P D' of degree <= 7), minimised exactly at the piece ends
// and at the real roots of P' D - P D'. Supporting vertices are found by hill
// climbing over the hull's vertex graph (exact on a convex polytope).
#include "detail/obb.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "detail/geometry.hpp"
#include "detail/hull3.hpp"
#include "detail/parallel.hpp"
#include "detail/polynomial.hpp"

namespace shapequery::detail {

namespace {

// A vector polynomial c0 + c1 x + c2 x^2.
struct VPoly {
  std::array<Vec3, 3> c{};
  Vec3 at(double x) const { return c[0] + x * c[1] + (x * x) * c[2]; }
  Vec3 slope(double x) const { return c[1] + (2 * x) * c[2]; }
  Polynomial dot_with(const Vec3& d) const { return {dot(c[0], d), dot(c[1], d), dot(c[2], d)}; }
};

struct ExactHull {
  std::vector<Vec3> pts;                       // centred, scaled to unit size
  std::vector<std::vector<index_t>> adj;       // vertex graph
  struct Edge {
    index_t u, v;
    Vec3 a, b;       // n1 = a + x b, x in [-t, t]: the Gauss arc
    double t;
    Vec3 mid;        // unit arc midpoint
    double half;     // half arc angle
    double sin_half, cos_half;
    Vec3 f1, f2;     // the two outward face normals
  };
  std::vector<Edge> edges;
  // Extreme vertex of a cube map of directions: starting points for climbs.
  static constexpr int K = 16;
  std::vector<index_t> table;

  static int cell(const Vec3& d) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    int f;
    double u, v, m;
    if (ax >= ay && ax >= az) f = d.x > 0 ? 0 : 1, u = d.y, v = d.z, m = ax;
    else if (ay >= az) f = d.y > 0 ? 2 : 3, u = d.x, v = d.z, m = ay;
    else f = d.z > 0 ? 4 : 5, u = d.x, v = d.y, m = az;
    if (!(m > 0)) return 0;
    const int i = std::min(K - 1, std::max(0, static_cast<int>((u / m + 1) * 0.5 * K)));
    const int j = std::min(K - 1, std::max(0, static_cast<int>((v / m + 1) * 0.5 * K)));
    return (f * K + i) * K + j;
  }
  void build_table() {
    table.assign(6 * K * K, 0);
    index_t v = 0;
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) {
          const double u = (i + 0.5) * 2.0 / K - 1, w = (j + 0.5) * 2.0 / K - 1;
          const double sgn = f % 2 == 0 ? 1 : -1;
          const Vec3 d = f < 2 ? Vec3{sgn, u, w} : f < 4 ? Vec3{u, sgn, w} : Vec3{u, w, sgn};
          v = climb(v, d, Vec3{});
          table[cell(d)] = v;
        }
  }
  index_t start(const Vec3& d) const { return table[cell(d)]; }

  // The vertex maximising d . p, from v (points are scaled to unit size); among
  // ties to rounding, the one that gains fastest along dd.
  index_t climb(index_t v, const Vec3& d, const Vec3& dd) const {
    const double tol = 1e-13 * norm(d);
    for (std::size_t step = 0; step < 4 * pts.size() + 8; ++step) {
      index_t next = v;
      double best = 0, best_slope = 0;
      for (index_t u : adj[v]) {
        const Vec3 e = pts[u] - pts[v];
        const double g = dot(d, e), s = dot(dd, e);
        if (g > best + tol || (g > -tol && std::abs(g - best) <= tol && s > best_slope && s > 0)) {
          next = u, best = std::max(g, best), best_slope = s;
        }
      }
      if (next == v) return v;
      v = next;
    }
    return v;
  }
};

struct PairBest {
  double volume = HUGE_VAL;
  Frame axes{};
};

// Minimises the volume over the family of edges (i, j); keeps the best in `best`.
void edge_pair(const ExactHull& h, std::size_t i, std::size_t j, std::array<index_t, 4>& sup,
               PairBest& best) {
  const auto& E1 = h.edges[i];
  const auto& E2 = h.edges[j];
  const Vec3 e2 = h.pts[E2.v] - h.pts[E2.u];
  const double e2sq = dot(e2, e2);
  const Vec3 m = cross(E2.f1, E2.f2);
  const Vec3 w1 = cross(e2, cross(m, E2.f1)), w2 = cross(e2, cross(E2.f2, m));
  // n2 = s (n1 x e2); on e2's arc iff n2 . (m x f1) >= 0 and n2 . (f2 x m) >= 0,
  // i.e. s (a + x b) . (e2 x w) >= 0: linear in x.
  for (double s : {1.0, -1.0}) {
    double lo = -E1.t, hi = E1.t;
    bool empty = false;
    for (const Vec3& w : {w1, w2}) {
      const double c0 = s * dot(E1.a, w), c1 = s * dot(E1.b, w);
      const double tol = 1e-15 * norm(w) * (1 + E1.t);
      if (std::abs(c1) <= tol) {
        if (c0 < -tol) empty = true;
      } else if (c1 > 0) {
        lo = std::max(lo, -c0 / c1);
      } else {
        hi = std::min(hi, -c0 / c1);
      }
    }
    if (empty || !(hi >= lo)) continue;
    VPoly N1{{E1.a, E1.b, Vec3{}}};
    VPoly N2{{s * cross(E1.a, e2), s * cross(E1.b, e2), Vec3{}}};
    // N3 = N1 x N2 = s ((N1.e2) N1 - |N1|^2 e2)
    const double ae = dot(E1.a, e2), be = dot(E1.b, e2);
    VPoly N3{{s * (ae * E1.a - e2), s * (ae * E1.b + be * E1.a), s * (be * E1.b - e2)}};
    VPoly M1{{-1.0 * E1.a, -1.0 * E1.b, Vec3{}}};
    VPoly M2{{-1.0 * N2.c[0], -1.0 * N2.c[1], Vec3{}}};
    VPoly M3{{-1.0 * N3.c[0], -1.0 * N3.c[1], -1.0 * N3.c[2]}};
    const std::array<const VPoly*, 4> dirs{&M1, &M2, &N3, &M3};
    // D = |N1|^2 |N2|^2 = (1 + x^2) |N2|^2
    const Polynomial N2sq = add_scaled(add_scaled(Polynomial{dot(N2.c[0], N2.c[0])}, Polynomial{0, 2 * dot(N2.c[0], N2.c[1])}),
                           Polynomial{0, 0, dot(N2.c[1], N2.c[1])});
    const Polynomial D = product(Polynomial{1, 0, 1}, N2sq);
    const double eps = 1e-12 * (1 + E1.t);
    double x = lo;
    for (int guard = 0; guard < 100000; ++guard) {
      for (int k = 0; k < 4; ++k) {
        const Vec3 d = dirs[k]->at(x);
        if (x == lo && k > 0) sup[k] = h.start(d);
        sup[k] = h.climb(sup[k], d, dirs[k]->slope(x));
      }
      double next = hi;
      for (int k = 0; k < 4; ++k) {
        const VPoly& dk = *dirs[k];
        const Vec3& pv = h.pts[sup[k]];
        for (index_t u : h.adj[sup[k]]) {
          const Vec3 e = h.pts[u] - pv;
          const double g1 = dot(dk.c[1], e);
          if (k < 2) {  // linear: u overtakes only where g rises through 0
            if (g1 > 0) {
              const double r = -dot(dk.c[0], e) / g1;
              if (r > x + eps && r < next) next = r;
            }
            continue;
          }
          const double g0 = dot(dk.c[0], e), g2 = dot(dk.c[2], e);
          // g <= 0 at x; a root in (x, next) only if g(next) >= 0 or g peaks above 0 inside
          const double ghi = g0 + next * (g1 + next * g2);
          if (ghi < 0) {
            if (!(g2 < 0)) continue;
            const double xv = -g1 / (2 * g2);
            if (!(xv > x && xv < next) || g0 + xv * (g1 + xv * g2) < 0) continue;
          }
          next = first_root_of_quadratic(Polynomial{g0, g1, g2}, x + eps, next);
        }
      }
      // volume on [x, next]: P / D with fixed supports
      const Polynomial P = product(product(N1.dot_with(h.pts[E1.u] - h.pts[sup[0]]),
                               N2.dot_with(h.pts[E2.u] - h.pts[sup[1]])),
                          N3.dot_with(h.pts[sup[2]] - h.pts[sup[3]]));
      const Polynomial G = add_scaled(product(derivative(P), D), product(P, derivative(D)), -1);
      RealRoots xs;
      xs.push_back(x);
      xs.push_back(next);
      if (may_vanish(G, x, next)) real_roots(G, x, next, xs);
      for (int q = 0; q < xs.n; ++q) {
        const double y = xs.x[q];
        const double d = evaluate(D, y);
        // the closed form with these supports; a new best is re-measured over
        // all hull vertices, so `best` only ever holds true volumes
        const Vec3 n2raw = N2.at(y);
        if (dot(n2raw, n2raw) <= 1e-18 * e2sq * (1 + y * y)) {
          // n1 is parallel to e2: every n2 on e2's arc is perpendicular to n1,
          // the family's limit is the best box about the axis n1
          const BoxCandidate c = best_about(h.pts, unit(N1.at(y)));
          // re-measured: the calipers' area is a guide, the box is what counts
          const double vol = c.volume < best.volume ? box_volume(h.pts, c.axes) : HUGE_VAL;
          if (vol < best.volume) best = {vol, c.axes};
          continue;
        }
        if (evaluate(P, y) / d < best.volume) {
          const Vec3 n1 = unit(N1.at(y));
          const Vec3 n2 = unit(n2raw - dot(n2raw, n1) * n1);  // orthogonal to rounding
          const Frame f{n1, n2, cross(n1, n2)};
          const double vol = box_volume(h.pts, f);
          if (vol < best.volume) best = {vol, f};
        }
      }
      if (next >= hi) break;
      x = std::max(next, x + eps);
      if (x >= hi) break;
    }
  }
}

// Builds the hull graph and edges (Gauss arcs from coplanar groups).
ExactHull exact_hull(const PointsView& points, const detail::HullTriangles& hull,
                     const std::vector<Vec3>& raw, Vec3& centre, double& scale) {
  ExactHull h;
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Vec3& p : raw) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  centre = 0.5 * (lo + hi);
  scale = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  for (const Vec3& p : raw) h.pts.push_back((1.0 / scale) * (p - centre));
  const auto nb = detail::face_neighbours(hull.faces, static_cast<index_t>(raw.size()));
  const auto group = detail::coplanar_groups(points, hull, nb);
  // a normal per group: the largest member's exact unit normal
  std::vector<Vec3> gn(hull.faces.size());
  std::vector<double> garea(hull.faces.size(), -1);
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const auto& t = hull.faces[f];
    const Vec3 n = detail::unit_normal(points.row(hull.vertices[t[0]]), points.row(hull.vertices[t[1]]),
                                       points.row(hull.vertices[t[2]]));
    const double area = detail::norm(cross(raw[t[1]] - raw[t[0]], raw[t[2]] - raw[t[0]]));
    const index_t g = group[f];
    if (detail::norm(n) > 0 && area > garea[g]) gn[g] = n, garea[g] = area;
  }
  h.adj.resize(raw.size());
  for (std::size_t f = 0; f < hull.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = hull.faces[f][k], b = hull.faces[f][(k + 1) % 3];
      const index_t g = nb[f][k];
      if (a < b) {
        h.adj[a].push_back(b), h.adj[b].push_back(a);
      }
      if (a >= b || g < 0 || group[f] == group[g]) continue;
      const Vec3 f1 = gn[group[f]], f2 = gn[group[g]];
      const Vec3 s = f1 + f2, d = f2 - f1;
      if (!(norm(s) > 0) || !(norm(d) > 0)) continue;
      // split the arc into pieces of at most 45 degrees, so that |x| <= tan(22.5)
      // and the polynomials in x stay well conditioned
      const Vec3 ma = unit(s), mb = unit(d - dot(d, ma) * ma);
      const double theta = 2 * std::atan2(norm(d), norm(s));
      const int pieces = std::max(1, static_cast<int>(std::ceil(theta / (0.25 * detail::pi))));
      Vec3 g0 = f1;
      for (int k = 1; k <= pieces; ++k) {
        const double phi = -0.5 * theta + theta * k / pieces;
        const Vec3 g1 = k == pieces ? f2 : std::cos(phi) * ma + std::sin(phi) * mb;
        const Vec3 ps = g0 + g1, pd = g1 - g0;
        ExactHull::Edge e;
        e.u = a, e.v = b, e.f1 = g0, e.f2 = g1;
        e.a = unit(ps);
        e.b = unit(pd - dot(pd, e.a) * e.a);
        e.t = norm(pd) / norm(ps);
        e.mid = e.a;
        e.half = std::atan(e.t);
        e.sin_half = std::sin(e.half), e.cos_half = std::cos(e.half);
        h.edges.push_back(e);
        g0 = g1;
      }
    }
  h.build_table();
  return h;
}

}  // namespace

BoxCandidate exact_box(const PointsView& points, const HullTriangles& hull,
                       const std::vector<Vec3>& raw) {
  Vec3 centre;
  double scale;
  const ExactHull h = exact_hull(points, hull, raw, centre, scale);
  const std::size_t n_edges = h.edges.size();
  const int workers = detail::worker_count(static_cast<index_t>(n_edges) * static_cast<index_t>(n_edges),
                                           1 << 18);
  // interleaved slices: the work per edge varies
  std::vector<PairBest> found(static_cast<std::size_t>(std::max(workers, 1)));
  detail::parallel_for(static_cast<index_t>(workers), workers, [&](int, index_t begin, index_t end) {
    for (index_t w = begin; w < end; ++w) {
      PairBest best;
      std::array<index_t, 4> sup{0, 0, 0, 0};
      const CancelPoll cancel;
      for (std::size_t i = static_cast<std::size_t>(w); i < n_edges; i += static_cast<std::size_t>(workers)) {
        cancel.poll();  // n_edges pairs follow
        const auto& E1 = h.edges[i];
        for (std::size_t j = i + 1; j < n_edges; ++j) {
          const auto& E2 = h.edges[j];
          // some n1 on arc 1 and n2 on arc 2 with n1 . n2 = 0 only if the
          // midpoints are within half1 + half2 of perpendicular
          const double reach = E1.half + E2.half + 1e-9;
          if (reach < 0.5 * detail::pi &&
              std::abs(dot(E1.mid, E2.mid)) > E1.sin_half * E2.cos_half + E1.cos_half * E2.sin_half + 1e-9)
            continue;
          edge_pair(h, i, j, sup, best);
        }
      }
      found[static_cast<std::size_t>(w)] = best;
    }
  });
  PairBest best;
  for (const auto& f : found)
    if (f.volume < best.volume) best = f;
  if (!(best.volume < HUGE_VAL)) return {Frame{}, HUGE_VAL};
  return {best.axes, box_volume(raw, best.axes)};
}

}  // namespace shapequery::detail
