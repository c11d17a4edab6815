// The CGAL translation unit of the hull queries: quickhull (convex_hull_3)
// behind an Akl-Toussaint filter, the Delaunay boundary, exact coplanarity
// and orientation. Epick: every decision is an exact predicate on input
// points; nothing here constructs new points.
#include "detail/hull3.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <sstream>
#include <string>
#include <utility>

#include "detail/disjoint_sets.hpp"
#include "detail/expansion.hpp"
#include "detail/kernel.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"

namespace shapequery::detail {

namespace {

using K = Kernel;
using Point = K::Point_3;

Point point(const PointsView& p, index_t i) {
  const double* r = p.row(i);
  return Point(r[0], r[1], r[2]);
}

// Not the indexed-output overload convex_hull_3(first, last, vertices, faces): in
// CGAL 5.5 it takes the kernel itself as traits, whose Plane_3 has rounded double
// coefficients, and fails on real scans (an assertion, or heap corruption without
// assertions, on 300k armadillo vertices). Convex_hull_traits_3 with Tag_true keeps
// planes as point triples and filters the predicate exactly.
using ExactTraits = CGAL::Convex_hull_traits_3<K, CGAL::Default, CGAL::Tag_true>;

// Quickhull's choice of the farthest outside point only orders the work: every
// point of an outside set is already strictly outside (an exact test), so any of
// them keeps the hull exact. CGAL compares the distances exactly, and among the
// nearly coplanar points of a rotated flat face nearly every comparison is a tie
// that falls back to GMP rationals (3.3 s against qhull's 3 ms on 1,536 faces).
// These traits compare them in doubles. The comparison also picks the fourth
// point of the first simplex: FastFarthestTraits is only used when the first three
// input points leave a point far (1e-10 L^3, the error is ~1e-15 L^3) off their plane.
struct FastFarthestTraits : ExactTraits {
  struct Less_signed_distance_to_plane_3 {
    using result_type = bool;
    bool operator()(const Plane_3& h, const Point& s1, const Point& s2) const {
      const Vec3 p{h.p().x(), h.p().y(), h.p().z()};
      const Vec3 n = cross(Vec3{h.q().x(), h.q().y(), h.q().z()} - p,
                           Vec3{h.r().x(), h.r().y(), h.r().z()} - p);
      return dot(n, Vec3{s1.x(), s1.y(), s1.z()} - p) < dot(n, Vec3{s2.x(), s2.y(), s2.z()} - p);
    }
  };
  Less_signed_distance_to_plane_3 less_signed_distance_to_plane_3_object() const { return {}; }
};

// The sign of CGAL::orientation(p, q, r, s), that of det [q - p; r - p; s - p],
// by Shewchuk's adaptive orient3d (det [a - d; b - d; c - d] for a, b, c, d =
// q, r, s, p): exact when orient3d_is_exact_for the coordinates (see
// AdaptiveTraits). CGAL's filter falls back to Mpzf rationals whenever its
// interval test fails, as on the nearly coplanar points of a rotated, subdivided
// flat face; orient3d's stages B and C settle nearly all of those in doubles.
CGAL::Orientation adaptive_orientation(const Point& p, const Point& q, const Point& r,
                                       const Point& s) {
  const double a[3] = {q.x(), q.y(), q.z()}, b[3] = {r.x(), r.y(), r.z()},
               c[3] = {s.x(), s.y(), s.z()}, d[3] = {p.x(), p.y(), p.z()};
  const double det = expansion::orient3d(a, b, c, d);
  return det > 0 ? CGAL::POSITIVE : det < 0 ? CGAL::NEGATIVE : CGAL::COPLANAR;
}

// Whether orient3d is exact on these points: every nonzero coordinate between
// 2^-200 and 2^200 in magnitude (no product it forms can underflow or overflow).
template <class Points>
bool adaptive_orientation_is_exact(const Points& pts) {
  double lo = HUGE_VAL, hi = 0;
  for (const Point& p : pts)
    for (int k = 0; k < 3; ++k) {
      const double x = std::abs(p[k]);
      if (x > 0) lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  return expansion::orient3d_is_exact_for(lo, hi);
}

// Base (ExactTraits or FastFarthestTraits) with every orientation decision of
// quickhull (which side of a facet a point lies, coplanarity, orientation)
// made by adaptive_orientation. Only for points adaptive_orientation_is_exact
// accepts. convex_hull_3 calls has_on_positive_side_3 through its generic
// Is_on_positive_side_of_plane_3 for these traits (its specialisation matches
// Convex_hull_traits_3 itself only), with no change of rounding mode:
// Shewchuk's arithmetic needs round-to-nearest.
template <class Base>
struct AdaptiveTraits : Base {
  using Plane_3 = typename Base::Plane_3;
  struct Orientation_3 {
    using result_type = CGAL::Orientation;
    CGAL::Orientation operator()(const Point& p, const Point& q, const Point& r,
                                 const Point& s) const {
      return adaptive_orientation(p, q, r, s);
    }
  };
  struct Coplanar_3 {
    using result_type = bool;
    bool operator()(const Point& p, const Point& q, const Point& r, const Point& s) const {
      return adaptive_orientation(p, q, r, s) == CGAL::COPLANAR;
    }
  };
  struct Has_on_positive_side_3 {
    using result_type = bool;
    bool operator()(const Plane_3& h, const Point& s) const {
      return adaptive_orientation(h.p(), h.q(), h.r(), s) == CGAL::POSITIVE;
    }
  };
  struct Oriented_side_3 {
    using result_type = CGAL::Oriented_side;
    CGAL::Oriented_side operator()(const Plane_3& h, const Point& s) const {
      return CGAL::Oriented_side(adaptive_orientation(h.p(), h.q(), h.r(), s));
    }
  };
  Orientation_3 orientation_3_object() const { return {}; }
  Coplanar_3 coplanar_3_object() const { return {}; }
  Has_on_positive_side_3 has_on_positive_side_3_object() const { return {}; }
  Oriented_side_3 oriented_side_3_object() const { return {}; }
};

// Moves to the front of `pts` three points spanning a large triangle, and says
// whether some point lies far enough off its plane for FastFarthestTraits.
bool lead_with_wide_triangle(std::vector<Point>& pts) {
  const auto at = [&](std::size_t i) { return Vec3{pts[i].x(), pts[i].y(), pts[i].z()}; };
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].x() < pts[lo].x()) lo = i;
    if (pts[i].x() > pts[hi].x()) hi = i;
  }
  const Vec3 a = at(lo), ab = at(hi) - a;
  std::size_t far = lo;
  double best = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = norm(cross(ab, at(i) - a));
    if (d > best) best = d, far = i;
  }
  const Vec3 n = cross(ab, at(far) - a);
  double height = 0, extent = 0;
  Vec3 lower = a, upper = a;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 p = at(i);
    height = std::max(height, std::abs(dot(n, p - a)));
    lower = {std::min(lower.x, p.x), std::min(lower.y, p.y), std::min(lower.z, p.z)};
    upper = {std::max(upper.x, p.x), std::max(upper.y, p.y), std::max(upper.z, p.z)};
  }
  extent = norm(upper - lower);
  if (!(height > 1e-10 * extent * extent * extent) || lo == hi || far == lo || far == hi)
    return false;
  // CGAL starts from the first point, the first point unequal to it and the
  // first point not collinear with those two.
  const Point first = pts[lo], second = pts[hi], third = pts[far];
  std::vector<Point> rest;
  rest.reserve(pts.size());
  rest.push_back(first), rest.push_back(second), rest.push_back(third);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (i != lo && i != hi && i != far) rest.push_back(pts[i]);
  pts.swap(rest);
  return true;
}

// Quickhull on the listed input indices. CGAL runs on plain points (its
// statically filtered predicates are faster than through an index adapter);
// the hull vertices are mapped back to input indices by their exact coordinates.
HullTriangles quickhull_indices(const PointsView& points, const std::vector<std::size_t>& ids) {
  std::vector<Point> input;
  input.reserve(ids.size());
  for (std::size_t i : ids) input.push_back(point(points, static_cast<index_t>(i)));
  // Quickhull walks its conflict lists in input order: a spatial (Hilbert) order
  // keeps them in cache, e.g. 1.5x faster on 10^6 points on a sphere.
  std::vector<Point> sorted = input;
  if (sorted.size() > 50000) CGAL::spatial_sort(sorted.begin(), sorted.end());
  std::vector<Point> vertices;
  std::vector<std::array<std::size_t, 3>> faces;
  CGAL::Convex_hull_3::internal::Indexed_triangle_set<decltype(vertices), decltype(faces)> its(
      vertices, faces);
  const bool adaptive = adaptive_orientation_is_exact(sorted);
  const bool fast = lead_with_wide_triangle(sorted);
  if (adaptive && fast)
    CGAL::convex_hull_3(sorted.begin(), sorted.end(), its, AdaptiveTraits<FastFarthestTraits>());
  else if (adaptive)
    CGAL::convex_hull_3(sorted.begin(), sorted.end(), its, AdaptiveTraits<ExactTraits>());
  else if (fast)
    CGAL::convex_hull_3(sorted.begin(), sorted.end(), its, FastFarthestTraits());
  else
    CGAL::convex_hull_3(sorted.begin(), sorted.end(), its, ExactTraits());
  struct Hash {
    std::size_t operator()(const Point& p) const {
      std::size_t h = 0;
      for (int k = 0; k < 3; ++k) {
        double x = p[k] == 0 ? 0.0 : p[k];  // -0 and +0 compare equal: hash them alike
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      }
      return h;
    }
  };
  std::unordered_map<Point, std::size_t, Hash> slot;
  slot.reserve(2 * vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) slot.emplace(vertices[v], v);
  HullTriangles out;
  out.vertices.assign(vertices.size(), -1);
  std::size_t found = 0;
  for (std::size_t k = 0; k < ids.size() && found < vertices.size(); ++k) {
    auto it = slot.find(input[k]);
    if (it != slot.end() && out.vertices[it->second] < 0) {
      out.vertices[it->second] = static_cast<index_t>(ids[k]);
      ++found;
    }
  }
  out.faces.reserve(faces.size());
  for (const auto& f : faces)
    out.faces.push_back({static_cast<index_t>(f[0]), static_cast<index_t>(f[1]),
                         static_cast<index_t>(f[2])});
  // The faces are consistently oriented, outward except in CGAL's special cases
  // (e.g. 4 points come out inward): test one face against a vertex off it.
  if (!out.faces.empty()) {
    const auto& f = out.faces[0];
    const auto at = [&](index_t local) { return point(points, out.vertices[local]); };
    for (index_t v = 0; v < static_cast<index_t>(out.vertices.size()); ++v) {
      const auto o = CGAL::orientation(at(f[0]), at(f[1]), at(f[2]), at(v));
      if (o == CGAL::COPLANAR) continue;
      if (o == CGAL::POSITIVE)
        for (auto& g : out.faces) std::swap(g[1], g[2]);
      break;
    }
  }
  return out;
}

// A plane with a conservative margin: a point p is certainly strictly inside
// when dot(normal, p) - offset < -margin.
struct Plane {
  Vec3 normal;
  double offset, margin;
};

// The facet planes of the hull of `ids` (a small set), margins covering the
// rounding of the facet normals and of the dot products with a wide safety factor.
std::vector<Plane> filter_planes(const PointsView& points, const std::vector<std::size_t>& ids,
                                 double scale) {
  const HullTriangles h = quickhull_indices(points, ids);
  std::vector<Plane> planes;
  for (const auto& f : h.faces) {
    const Vec3 a = position(points.data, h.vertices[f[0]]);
    const Vec3 b = position(points.data, h.vertices[f[1]]);
    const Vec3 c = position(points.data, h.vertices[f[2]]);
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    if (!(len > 0)) continue;  // cannot happen for a hull facet of input points; be safe
    const Vec3 u = (1.0 / len) * n;
    const double skew = norm(b - a) * norm(c - a) / len;  // 1 / sin(angle at a)
    planes.push_back({u, dot(u, a), 1e-10 * scale * std::max(1.0, skew)});
  }
  return planes;
}

// Akl-Toussaint: drops the points of `ids` strictly inside the polytope spanned by
// their extreme points along `dirs`. Returns `ids` unchanged when that polytope is
// flat. Conservative: a dropped point is strictly inside the hull, so never a vertex.
std::vector<std::size_t> drop_interior(const PointsView& points, std::vector<std::size_t> ids,
                                       const std::vector<Vec3>& dirs) {
  const index_t m = static_cast<index_t>(ids.size());
  const std::size_t k = dirs.size();
  const int workers = worker_count(m, index_t{1} << 15);
  std::vector<std::vector<std::pair<double, std::size_t>>> best(
      static_cast<std::size_t>(workers),
      std::vector<std::pair<double, std::size_t>>(k, {-HUGE_VAL, 0}));
  parallel_for(m, workers, [&](int w, index_t begin, index_t end) {
    auto& mine = best[w];
    for (index_t i = begin; i < end; ++i) {
      const Vec3 p = position(points.data, static_cast<index_t>(ids[i]));
      for (std::size_t d = 0; d < k; ++d) {
        const double v = dot(dirs[d], p);
        if (v > mine[d].first) mine[d] = {v, ids[i]};
      }
    }
  });
  std::vector<std::size_t> extremes;
  for (std::size_t d = 0; d < k; ++d) {
    auto winner = best[0][d];
    for (const auto& b : best)
      if (b[d].first > winner.first) winner = b[d];
    extremes.push_back(winner.second);
  }
  std::sort(extremes.begin(), extremes.end());
  extremes.erase(std::unique(extremes.begin(), extremes.end()), extremes.end());
  if (extremes.size() < 4) return ids;
  // A flat set of extremes would make quickhull return a flat hull: keep everything.
  bool solid = false;
  const auto at = [&](std::size_t e) { return point(points, static_cast<index_t>(e)); };
  const Point a = at(extremes[0]);
  for (std::size_t i = 1; i < extremes.size() && !solid; ++i)
    for (std::size_t j = i + 1; j < extremes.size() && !solid; ++j)
      for (std::size_t l = j + 1; l < extremes.size() && !solid; ++l)
        solid = CGAL::orientation(a, at(extremes[i]), at(extremes[j]), at(extremes[l])) !=
                CGAL::COPLANAR;
  if (!solid) return ids;
  double scale = 0;
  Vec3 centre{};
  for (std::size_t e : extremes) {
    const Vec3 p = position(points.data, static_cast<index_t>(e));
    scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    centre += p;
  }
  centre = (1.0 / static_cast<double>(extremes.size())) * centre;
  const std::vector<Plane> planes = filter_planes(points, extremes, scale);
  // Inside the ball of radius `inner` about the centre means inside every plane.
  double inner = HUGE_VAL;
  for (const Plane& pl : planes) inner = std::min(inner, pl.offset - dot(pl.normal, centre) - 2 * pl.margin);
  const double inner2 = inner > 0 ? inner * inner * (1 - 1e-9) : -1.0;
  std::vector<std::vector<std::size_t>> kept(static_cast<std::size_t>(workers));
  parallel_for(m, workers, [&](int w, index_t begin, index_t end) {
    auto& out = kept[w];
    for (index_t i = begin; i < end; ++i) {
      const Vec3 p = position(points.data, static_cast<index_t>(ids[i]));
      const Vec3 r = p - centre;
      if (dot(r, r) < inner2) continue;
      bool keep = false;
      for (const Plane& pl : planes)
        if (dot(pl.normal, p) - pl.offset >= -pl.margin) {
          keep = true;
          break;
        }
      if (keep) out.push_back(ids[i]);
    }
  });
  std::vector<std::size_t> survivors;
  std::size_t total = 0;
  for (const auto& v : kept) total += v.size();
  survivors.reserve(total);
  for (const auto& v : kept) survivors.insert(survivors.end(), v.begin(), v.end());
  return survivors;
}

std::vector<Vec3> box_directions() {  // the 26 directions of {-1, 0, 1}^3 \ 0
  std::vector<Vec3> dirs;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) dirs.push_back(Vec3{double(x), double(y), double(z)});
  return dirs;
}

std::vector<Vec3> sphere_directions(int k) {  // a Fibonacci sphere
  std::vector<Vec3> dirs;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < k; ++i) {
    const double z = 1 - (2 * i + 1.0) / k, r = std::sqrt(1 - z * z), t = golden * i;
    dirs.push_back({r * std::cos(t), r * std::sin(t), z});
  }
  return dirs;
}

std::string row_text(const PointsView& p, index_t i) {
  std::ostringstream s;
  s.precision(17);
  const double* r = p.row(i);
  s << '(' << r[0] << ", " << r[1] << ", " << r[2] << ')';
  return s.str();
}

}  // namespace

void check_full_dimensional(const PointsView& points, const char* name) {
  check_points(points, name);
  const std::string label(name);
  if (points.dim != 3) throw InvalidInput(label + " must have 3 columns for a 3-D hull");
  if (points.n < 4)
    throw DegenerateInput(label + ": a 3-D hull needs at least 4 points, got " +
                          std::to_string(points.n));
  const index_t n = points.n;
  const Point p0 = point(points, 0);
  index_t i1 = 1;
  while (i1 < n && point(points, i1) == p0) ++i1;
  if (i1 == n)
    throw DegenerateInput(label + ": all " + std::to_string(n) + " points coincide at " +
                          row_text(points, 0) + " (rank 0)");
  const Point p1 = point(points, i1);
  index_t i2 = i1 + 1;
  while (i2 < n && CGAL::collinear(p0, p1, point(points, i2))) ++i2;
  if (i2 == n)
    throw DegenerateInput(label + ": all " + std::to_string(n) +
                          " points are collinear (rank 1), on the line through " +
                          row_text(points, 0) + " and " + row_text(points, i1));
  const Point p2 = point(points, i2);
  index_t i3 = i2 + 1;
  while (i3 < n && CGAL::orientation(p0, p1, p2, point(points, i3)) == CGAL::COPLANAR) ++i3;
  if (i3 == n)
    throw DegenerateInput(label + ": all " + std::to_string(n) +
                          " points are coplanar (rank 2), in the plane through points 0, " +
                          std::to_string(i1) + " and " + std::to_string(i2));
}

HullTriangles hull_quickhull(const PointsView& points, const char* name) {
  check_full_dimensional(points, name);
  std::vector<std::size_t> ids(static_cast<std::size_t>(points.n));
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  if (points.n >= 4096) {
    const std::size_t before = ids.size();
    ids = drop_interior(points, std::move(ids), box_directions());
    // Interior-rich input (e.g. a ball): a finer polytope on what is left.
    if (ids.size() >= 16384 && ids.size() * 2 < before)
      ids = drop_interior(points, std::move(ids), sphere_directions(160));
  }
  return quickhull_indices(points, ids);
}

HullTriangles hull_delaunay(const PointsView& points, const char* name) {
  check_full_dimensional(points, name);
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<index_t, K>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb>;
  using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
  std::vector<std::pair<Point, index_t>> input;
  input.reserve(static_cast<std::size_t>(points.n));
  for (index_t i = 0; i < points.n; ++i) input.emplace_back(point(points, i), i);
  Delaunay dt(input.begin(), input.end());
  HullTriangles out;
  std::vector<index_t> local(static_cast<std::size_t>(points.n), -1);
  const auto id = [&](Delaunay::Vertex_handle v) {
    index_t& slot = local[v->info()];
    if (slot < 0) {
      slot = static_cast<index_t>(out.vertices.size());
      out.vertices.push_back(v->info());
    }
    return slot;
  };
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    if (!dt.is_infinite(c)) continue;
    const int i = c->index(dt.infinite_vertex());
    Delaunay::Vertex_handle v[3];
    for (int j = 0; j < 3; ++j) v[j] = c->vertex(Delaunay::vertex_triple_index(i, j));
    // Orient outward: the finite cell across the facet lies inside.
    const auto mirror = c->neighbor(i);
    const Point& inner = mirror->vertex(mirror->index(c))->point();
    if (CGAL::orientation(v[0]->point(), v[1]->point(), v[2]->point(), inner) ==
        CGAL::POSITIVE)
      std::swap(v[1], v[2]);
    out.faces.push_back({id(v[0]), id(v[1]), id(v[2])});
  }
  return out;
}

namespace {

// Double-double arithmetic (Dekker, Knuth): about 106 bits, enough that a
// triangle's normal is correctly rounded short of near-collinear slivers.
struct DD {
  double hi, lo;
};
DD two_diff(double a, double b) {
  const double s = a - b, bb = s - a;
  return {s, (a - (s - bb)) - (b + bb)};
}
DD mul(const DD& x, const DD& y) {
  const double p = x.hi * y.hi;
  const double e = std::fma(x.hi, y.hi, -p) + (x.hi * y.lo + x.lo * y.hi);
  const double s = p + e;
  return {s, e - (s - p)};
}
DD sub(const DD& x, const DD& y) {
  const double s = x.hi - y.hi, bb = s - x.hi;
  const double e = ((x.hi - (s - bb)) - (y.hi + bb)) + (x.lo - y.lo);
  const double r = s + e;
  return {r, e - (r - s)};
}

}  // namespace

Vec3 unit_normal(const double* a, const double* b, const double* c) {
  const DD ux = two_diff(b[0], a[0]), uy = two_diff(b[1], a[1]), uz = two_diff(b[2], a[2]);
  const DD vx = two_diff(c[0], a[0]), vy = two_diff(c[1], a[1]), vz = two_diff(c[2], a[2]);
  const DD nx = sub(mul(uy, vz), mul(uz, vy)), ny = sub(mul(uz, vx), mul(ux, vz)),
           nz = sub(mul(ux, vy), mul(uy, vx));
  const Vec3 n{nx.hi + nx.lo, ny.hi + ny.lo, nz.hi + nz.lo};
  const double len = norm(n);
  const Vec3 u{ux.hi, uy.hi, uz.hi}, v{vx.hi, vy.hi, vz.hi};
  if (len > 1e-24 * norm(u) * norm(v)) return (1.0 / len) * n;
  // A near-collinear sliver: rational arithmetic.
  using Q = CGAL::Exact_rational;
  const Q qx = Q(b[0]) - Q(a[0]), qy = Q(b[1]) - Q(a[1]), qz = Q(b[2]) - Q(a[2]);
  const Q rx = Q(c[0]) - Q(a[0]), ry = Q(c[1]) - Q(a[1]), rz = Q(c[2]) - Q(a[2]);
  const Vec3 e{CGAL::to_double(qy * rz - qz * ry), CGAL::to_double(qz * rx - qx * rz),
               CGAL::to_double(qx * ry - qy * rx)};
  const double elen = norm(e);
  return elen > 0 ? (1.0 / elen) * e : Vec3{};
}

int orientation(const double* a, const double* b, const double* c, const double* d) {
  const Point p(a[0], a[1], a[2]), q(b[0], b[1], b[2]), r(c[0], c[1], c[2]), s(d[0], d[1], d[2]);
  const Point four[4] = {p, q, r, s};
  if (adaptive_orientation_is_exact(four)) return static_cast<int>(adaptive_orientation(p, q, r, s));
  return static_cast<int>(CGAL::orientation(p, q, r, s));
}

std::vector<std::array<index_t, 3>> face_neighbours(const std::vector<std::array<index_t, 3>>& faces,
                                                    index_t n_vertices) {
  const std::size_t m = faces.size();
  std::vector<std::pair<index_t, index_t>> edges;  // (a * n + b, 3 f + i)
  edges.reserve(3 * m);
  for (std::size_t f = 0; f < m; ++f)
    for (int i = 0; i < 3; ++i)
      edges.emplace_back(faces[f][i] * n_vertices + faces[f][(i + 1) % 3],
                         static_cast<index_t>(3 * f + i));
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<index_t, 3>> out(m, {-1, -1, -1});
  for (std::size_t f = 0; f < m; ++f)
    for (int i = 0; i < 3; ++i) {
      const index_t key = faces[f][(i + 1) % 3] * n_vertices + faces[f][i];
      auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(key, index_t{-1}));
      if (it != edges.end() && it->first == key) out[f][i] = it->second / 3;
    }
  return out;
}

std::vector<index_t> coplanar_groups(const PointsView& points, const HullTriangles& hull,
                                     const std::vector<std::array<index_t, 3>>& nb,
                                     std::vector<char>* flat_out) {
  const index_t m = static_cast<index_t>(hull.faces.size());
  const auto at = [&](index_t local) { return points.row(hull.vertices[local]); };
  const auto pt = [&](index_t local) { return point(points, hull.vertices[local]); };
  // Quickhull can leave triangles of three collinear vertices along an edge of
  // the hull (points on a crease); such a triangle is "coplanar" with anything and
  // must not join the faces on both sides of the crease.
  std::vector<char> flat(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f) {
    const auto& F = hull.faces[f];
    flat[f] = CGAL::collinear(pt(F[0]), pt(F[1]), pt(F[2]));
  }
  DisjointSets groups(m);
  for (index_t f = 0; f < m; ++f)
    for (int i = 0; i < 3; ++i) {
      const index_t g = nb[f][i];
      if (g <= f || flat[f] || flat[g]) continue;
      const auto& F = hull.faces[f];
      const auto& G = hull.faces[g];
      index_t opposite = G[0];
      for (int j = 0; j < 3; ++j)
        if (G[j] != F[i] && G[j] != F[(i + 1) % 3]) opposite = G[j];
      if (orientation(at(F[0]), at(F[1]), at(F[2]), at(opposite)) == 0) groups.unite(f, g);
    }
  // A flat triangle lies in the plane of each of its neighbours: join one that is
  // solid (or already joined), so that polygons stay planar.
  std::vector<char> placed(flat.begin(), flat.end());
  for (auto& x : placed) x = !x;
  for (bool progress = true; progress;) {
    progress = false;
    for (index_t f = 0; f < m; ++f) {
      if (placed[f]) continue;
      for (int i = 0; i < 3 && !placed[f]; ++i) {
        const index_t g = nb[f][i];
        if (g >= 0 && placed[g]) groups.unite(f, g), placed[f] = 1, progress = true;
      }
    }
  }
  if (flat_out) *flat_out = std::move(flat);
  std::vector<index_t> label(static_cast<std::size_t>(m), -1);
  index_t count = 0;
  for (index_t f = 0; f < m; ++f) {
    const index_t r = groups.find(f);
    if (label[r] < 0) label[r] = count++;
    label[f] = label[r];
  }
  return label;
}

void merge_coplanar_faces(const PointsView& points, const HullTriangles& hull,
                          std::vector<index_t>& offsets, std::vector<index_t>& indices) {
  const index_t nv = static_cast<index_t>(hull.vertices.size());
  const index_t m = static_cast<index_t>(hull.faces.size());
  const auto nb = face_neighbours(hull.faces, nv);
  const std::vector<index_t> group = coplanar_groups(points, hull, nb);
  // Faces by group, groups numbered by their first face (a stable order).
  std::vector<std::vector<index_t>> members(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f) members[group[f]].push_back(f);
  std::vector<index_t> next(static_cast<std::size_t>(nv), -1);
  offsets.assign(1, 0);
  indices.clear();
  for (index_t r = 0; r < m; ++r) {
    const auto& faces_of_r = members[r];
    if (faces_of_r.empty()) continue;
    index_t start = -1;
    for (index_t f : faces_of_r)
      for (int i = 0; i < 3; ++i) {
        const index_t g = nb[f][i];
        if (g >= 0 && group[g] == r) continue;
        const index_t a = hull.faces[f][i];
        next[a] = hull.faces[f][(i + 1) % 3];
        if (start < 0 || a < start) start = a;
      }
    index_t v = start;
    do {
      indices.push_back(v);
      const index_t w = next[v];
      next[v] = -1;
      v = w;
    } while (v != start && v >= 0);
    offsets.push_back(static_cast<index_t>(indices.size()));
  }
}

}  // namespace shapequery::detail
