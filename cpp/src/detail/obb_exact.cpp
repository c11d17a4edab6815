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
#include <atomic>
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
  // Per hull edge (one per vertex pair): its arc pieces edges[first, last) and
  // a cap that holds its whole Gauss arc (a point for an edge inside a flat face).
  struct Span {
    std::size_t first, last;
    Vec3 mid;
    double half, sin_half, cos_half;
  };
  std::vector<Span> spans;
  std::vector<std::vector<index_t>> adj_span;  // parallel to adj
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

// The hull's width over the directions n1 = a + x b of an edge's Gauss arc,
// bounded from below. The width is W(x) = max_v n1 . (p_u - p_v) / |n1| over the
// vertices v (u is the edge's end, flush at every n1 of the arc). Walking the
// vertex that supports -n1 splits the arc into pieces; on each piece
// f_v(x) = n1 . (p_u - p_v) / |n1| is R cos(theta - phi) in the arc angle theta,
// concave where positive, so on any interval of the piece W >= f_v >= the lesser
// of f_v at the interval's ends, whether or not v was the true support (rounding):
// the bound needs no exact climb.
struct ArcWidths {
  struct Piece {
    double end;  // x where the piece ends (the next one starts)
    index_t v;   // its support of -n1
  };
  std::vector<std::vector<Piece>> pieces;  // per edge, in increasing x
  std::vector<double> least;               // per edge, over the whole arc

  // The dot products carry ~1e-16 of the unit-size hull: stay below them.
  static constexpr double rounding = 1e-13;

  static double f(const ExactHull& h, const ExactHull::Edge& E, index_t v, double x) {
    return dot(E.a + x * E.b, h.pts[E.u] - h.pts[v]) / std::sqrt(1 + x * x);
  }
  // Over x in [lo, hi] of edge i's arc.
  double over(const ExactHull& h, std::size_t i, double lo, double hi) const {
    const auto& E = h.edges[i];
    double x = -E.t, w = HUGE_VAL;
    for (const Piece& p : pieces[i]) {
      const double a = std::max(x, lo), b = std::min(p.end, hi);
      if (a <= b) w = std::min({w, f(h, E, p.v, a), f(h, E, p.v, b)});
      x = p.end;
      if (x >= hi) break;
    }
    return w < HUGE_VAL ? std::max(0.0, w - rounding) : least[i];
  }
  void walk(const ExactHull& h, std::size_t i, index_t& sup) {
    const auto& E = h.edges[i];
    const Vec3 c0 = -1.0 * E.a, c1 = -1.0 * E.b;  // -n1 = c0 + x c1
    const double eps = 1e-12 * (1 + E.t);
    double x = -E.t, w = HUGE_VAL;
    auto& out = pieces[i];
    for (int guard = 0; guard < 100000; ++guard) {
      sup = h.climb(sup, c0 + x * c1, c1);
      double next = E.t;
      for (index_t u : h.adj[sup]) {  // u overtakes where (c0 + x c1) . e rises through 0
        const Vec3 e = h.pts[u] - h.pts[sup];
        const double g1 = dot(c1, e);
        if (g1 > 0) {
          const double r = -dot(c0, e) / g1;
          if (r > x + eps && r < next) next = r;
        }
      }
      w = std::min({w, f(h, E, sup, x), f(h, E, sup, next)});
      out.push_back({next, sup});
      if (next >= E.t) break;
      x = next;
    }
    out.back().end = E.t;  // the guard's end too: the pieces cover the arc
    least[i] = std::max(0.0, w - rounding);
  }
};

// Pairs of edges in order of the bound, each worker taking every workers-th
// first edge; only the families that can hold a box below the best found so far
// are solved.
struct PairSearch {
  ArcWidths widths;
  std::vector<index_t> by_width;   // edges by increasing least width
  double thinnest = 0;             // the hull's least width, from below
  std::atomic<double> bound{HUGE_VAL};  // the best volume of any worker, times 1 + slack

  // Relative slack on the pruning test: a family is skipped only when its bound
  // is above every box found by more than rounding, so the minimum is never skipped.
  static constexpr double slack = 1e-9;

  void offer(double volume) {
    const double b = volume * (1 + slack);
    double seen = bound.load(std::memory_order_relaxed);
    while (b < seen && !bound.compare_exchange_weak(seen, b, std::memory_order_relaxed)) {
    }
  }
  // A box with n1 on arc 1 and n2 on arc 2 has volume >= w(n1) w(n2) w(n3) with
  // w(n3) >= thinnest.
  bool may_improve(double w1, double w2) const {
    return may_hold(w1 * w2 * thinnest);
  }
  bool may_hold(double least_volume) const { return least_volume < bound.load(std::memory_order_relaxed); }
};

// Minimises the volume over the family of edges (i, j); keeps the best in `best`.
void edge_pair(const ExactHull& h, const PairSearch& search, std::size_t i, std::size_t j,
               std::array<index_t, 4>& sup, PairBest& best) {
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
    // Lower bounds on the three widths over the family; skip it if their product
    // cannot beat the best box yet.
    const Vec3 n2lo = N2.at(lo), n2hi = N2.at(hi);
    // where n2 vanishes (n1 parallel to e2) the family's n2 is any of arc 2
    const bool regular = dot(n2lo, n2lo) > 1e-12 * e2sq && dot(n2hi, n2hi) > 1e-12 * e2sq;
    {
      // n2 is linear in x, its arc parameter (n2 . b2) / (n2 . a2) monotone: the
      // family's n2 runs between its values at lo and hi
      const double ylo = dot(n2lo, E2.b) / dot(n2lo, E2.a), yhi = dot(n2hi, E2.b) / dot(n2hi, E2.a);
      const double w1 = search.widths.over(h, i, lo, hi);
      const double w2 = regular && std::isfinite(ylo) && std::isfinite(yhi)
                            ? search.widths.over(h, j, std::max(-E2.t, std::min(ylo, yhi)),
                                                 std::min(E2.t, std::max(ylo, yhi)))
                            : search.widths.least[j];
      if (!search.may_improve(w1, w2)) continue;
      if (regular) {
        // w(n3) >= n3 . (p - q) / |n3| for any two vertices: with the supports of
        // +-n3 in the middle of the family, the least of that quadratic over
        // the largest |N3| = |N1| |N2| (both convex in x, largest at an end)
        const Vec3 d3 = N3.at(0.5 * (lo + hi));
        sup[2] = h.climb(h.start(d3), d3, Vec3{});
        sup[3] = h.climb(h.start(-1.0 * d3), -1.0 * d3, Vec3{});
        const Polynomial num = N3.dot_with(h.pts[sup[2]] - h.pts[sup[3]]);
        double least = std::min(evaluate(num, lo), evaluate(num, hi));
        if (num.c[2] > 0) {
          const double xv = -num.c[1] / (2 * num.c[2]);
          if (xv > lo && xv < hi) least = std::min(least, evaluate(num, xv));
        }
        const double size = std::sqrt((1 + std::max(lo * lo, hi * hi)) *
                                      std::max(dot(n2lo, n2lo), dot(n2hi, n2hi)));
        const double w3 = least > 0 ? least / size - ArcWidths::rounding : 0;
        if (!search.may_hold(w1 * w2 * std::max(w3, search.thinnest))) continue;
      }
    }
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
        if (x == lo && (k == 1 || (k > 1 && !regular))) sup[k] = h.start(d);  // else from the bound's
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
  h.adj_span.resize(raw.size());
  for (std::size_t f = 0; f < hull.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = hull.faces[f][k], b = hull.faces[f][(k + 1) % 3];
      const index_t g = nb[f][k];
      if (a >= b) continue;
      const auto span = static_cast<index_t>(h.spans.size());
      h.adj[a].push_back(b), h.adj[b].push_back(a);
      h.adj_span[a].push_back(span), h.adj_span[b].push_back(span);
      h.spans.push_back({h.edges.size(), h.edges.size(), gn[group[f]], detail::pi, 0, -1});  // unknown: any direction
      if (g < 0) continue;
      if (group[f] == group[g]) {
        h.spans.back().half = 0, h.spans.back().sin_half = 0, h.spans.back().cos_half = 1;
        continue;
      }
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
      h.spans.back() = {h.spans.back().first, h.edges.size(), unit(s), 0.5 * theta, std::sin(0.5 * theta),
                        std::cos(0.5 * theta)};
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
  if (n_edges == 0) return {Frame{}, HUGE_VAL};
  PairSearch search;
  search.widths.pieces.resize(n_edges);
  search.widths.least.resize(n_edges);
  {
    const int workers = detail::worker_count(static_cast<index_t>(n_edges) * 64, 1 << 14);
    detail::parallel_for(static_cast<index_t>(n_edges), workers, [&](int, index_t begin, index_t end) {
      const CancelPoll cancel;
      index_t sup = h.start(-1.0 * h.edges[static_cast<std::size_t>(begin)].a);
      for (index_t i = begin; i < end; ++i) {
        if ((i & 255) == 0) cancel.poll();
        search.widths.walk(h, static_cast<std::size_t>(i), sup);
      }
    });
  }
  search.by_width.resize(n_edges);
  for (std::size_t i = 0; i < n_edges; ++i) search.by_width[i] = static_cast<index_t>(i);
  std::sort(search.by_width.begin(), search.by_width.end(), [&](index_t a, index_t b) {
    return search.widths.least[a] < search.widths.least[b] || (search.widths.least[a] == search.widths.least[b] && a < b);
  });
  // the least width of a polytope is across a face and a vertex or two edges: a
  // direction on some edge's arc, so the least of the arcs' bounds is below it
  search.thinnest = search.widths.least[search.by_width[0]];
  // A first bound: the best box about the thinnest arcs' midpoints.
  PairBest seed;
  for (std::size_t k = 0; k < std::min<std::size_t>(8, n_edges); ++k) {
    const BoxCandidate c = best_about(h.pts, h.edges[search.by_width[k]].a);
    const double vol = c.volume < seed.volume ? box_volume(h.pts, c.axes) : HUGE_VAL;
    if (vol < seed.volume) seed = {vol, c.axes};
  }
  search.offer(seed.volume);

  std::vector<index_t> rank(n_edges);
  for (std::size_t r = 0; r < n_edges; ++r) rank[search.by_width[r]] = static_cast<index_t>(r);
  double mean_half = 0;
  for (const auto& e : h.edges) mean_half += e.half / static_cast<double>(n_edges);

  const int workers = detail::worker_count(static_cast<index_t>(n_edges) * static_cast<index_t>(n_edges),
                                           1 << 18);
  // interleaved slices: the work per edge varies, and falls along the order
  std::vector<PairBest> found(static_cast<std::size_t>(std::max(workers, 1)));
  detail::parallel_for(static_cast<index_t>(workers), workers, [&](int, index_t begin, index_t end) {
    std::vector<unsigned> queued(h.pts.size(), 0), done(h.pts.size(), 0);
    std::vector<index_t> stack;
    unsigned colour = 0;
    for (index_t w = begin; w < end; ++w) {
      PairBest best;
      std::array<index_t, 4> sup{0, 0, 0, 0};
      std::size_t first = n_edges;  // the first edge of the last family solved
      const CancelPoll cancel;
      for (std::size_t r = static_cast<std::size_t>(w); r < n_edges; r += static_cast<std::size_t>(workers)) {
        cancel.poll();
        const std::size_t i = search.by_width[r];
        const double w1 = search.widths.least[i];
        // every later partner is at least as wide as this edge
        if (!search.may_improve(w1, w1)) break;
        const auto& E1 = h.edges[i];
        // some n1 on arc 1 and n2 on a cap (m, half) with n1 . n2 = 0 only if m is
        // within half1 + half of perpendicular to arc 1's midpoint
        const auto sidepodal = [&](const ExactHull::Span& c) {
          return E1.half + c.half + 1e-9 >= 0.5 * detail::pi ||
                 std::abs(dot(E1.mid, c.mid)) <= E1.sin_half * c.cos_half + E1.cos_half * c.sin_half + 1e-9;
        };
        const auto solve = [&](std::size_t j) {
          const auto& E2 = h.edges[j];
          if (std::abs(dot(E1.mid, E2.mid)) > E1.sin_half * E2.cos_half + E1.cos_half * E2.sin_half + 1e-9 &&
              E1.half + E2.half + 1e-9 < 0.5 * detail::pi)
            return;
          const double before = best.volume;
          if (std::min(i, j) != first) first = std::min(i, j), sup[0] = h.start(-1.0 * h.edges[first].a);
          edge_pair(h, search, first, std::max(i, j), sup, best);
          if (best.volume < before) search.offer(best.volume);
        };
        // The partners below the bound are a prefix of the order; when it is
        // longer than the edges whose arcs meet arc 1's perpendicular band,
        // Jylanki's sidepodal search walks that band instead: the hull vertices
        // whose normal cones meet the (connected) band are connected through the
        // edges whose arcs meet it, so a search from one of them, crossing only
        // such edges, finds every edge that can form a family with arc 1.
        const double limit = search.bound.load(std::memory_order_relaxed) / (w1 * search.thinnest);
        const auto stop = std::upper_bound(search.by_width.begin() + static_cast<std::ptrdiff_t>(r) + 1, search.by_width.end(),
                                           limit, [&](double x, index_t e) { return x < search.widths.least[e]; });
        const auto prefix = static_cast<double>(stop - search.by_width.begin()) - static_cast<double>(r) - 1;
        const double band = static_cast<double>(n_edges) * std::min(1.0, std::sin(E1.half + mean_half));
        if (prefix < 4 * band + 64) {
          for (std::size_t q = r + 1; q < n_edges; ++q) {
            if ((q & 4095) == 0) cancel.poll();
            const std::size_t j = search.by_width[q];
            if (!search.may_improve(w1, search.widths.least[j])) break;
            solve(j);
          }
          continue;
        }
        if (++colour == 0) {  // wrapped: clear the marks
          std::fill(queued.begin(), queued.end(), 0u), std::fill(done.begin(), done.end(), 0u);
          colour = 1;
        }
        const Vec3 across = unit(cross(E1.mid, std::abs(E1.mid.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
        const index_t v0 = h.climb(h.start(across), across, Vec3{});
        stack.assign(1, v0);
        queued[v0] = colour;
        while (!stack.empty()) {
          const index_t v = stack.back();
          stack.pop_back();
          done[v] = colour;
          for (std::size_t k = 0; k < h.adj[v].size(); ++k) {
            const index_t u = h.adj[v][k];
            if (done[u] == colour) continue;  // that edge was seen from u
            const auto& span = h.spans[h.adj_span[v][k]];
            if (!sidepodal(span)) continue;
            for (std::size_t j = span.first; j < span.last; ++j) {
              if (rank[j] > static_cast<index_t>(r) && search.may_improve(w1, search.widths.least[j])) solve(j);
            }
            if (queued[u] != colour) queued[u] = colour, stack.push_back(u);
          }
        }
      }
      found[static_cast<std::size_t>(w)] = best;
    }
  });
  PairBest best = seed;
  for (const auto& f : found)
    if (f.volume < best.volume) best = f;
  if (!(best.volume < HUGE_VAL)) return {Frame{}, HUGE_VAL};
  return {best.axes, box_volume(raw, best.axes)};
}

}  // namespace shapequery::detail
