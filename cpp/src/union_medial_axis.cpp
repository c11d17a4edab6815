#include "shapequery/union_medial_axis.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "detail/alpha_complex.hpp"
#include "detail/delaunay_triangulation.hpp"
#include "detail/disjoint_sets.hpp"
#include "detail/regular_triangulation.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

namespace {

using Vec = std::array<double, 3>;

/// Boundary vertices closer than this fraction of the union's size are one point.
/// Polar balls meet at their sample only up to the error of their centres, and
/// three spheres of close centres amplify it: four polar balls of a sphere sample,
/// centres 1e-4 apart, put the sample's copies 7e-9 apart. Sites that close cannot
/// be told apart by the bisector tests anyway.
constexpr double coincident = 1e-7;
/// The power offset K is classified with, as a fraction of the union's squared size.
constexpr double power_tolerance = 1e-12;
/// A corner this close to a bisector, as a fraction of the union's size, is on it.
constexpr double on_plane = 1e-12;
/// Corners of the axis closer than this fraction of the union's size are one.
constexpr double merge_distance = 1e-8;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm2(const Vec& a) { return dot(a, a); }

template <class P>
Vec vec(const P& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// A vertex of the boundary of the union: a point on the spheres of `balls`
/// (three, or more where more spheres pass through one point) inside no ball.
struct BoundaryVertex {
  Vec at;
  std::vector<index_t> balls;  // ascending
};

bool on_sphere_of(const BoundaryVertex& v, index_t ball) {
  return std::binary_search(v.balls.begin(), v.balls.end(), ball);
}

/// One vertex for the copies of a point found from several triangles: the polar
/// balls of a sample all pass through it, so each sample is the vertex of many
/// triangles' power edges, computed apart to within rounding (`tolerance`).
std::vector<BoundaryVertex> merge_coincident(std::vector<BoundaryVertex> found, double tolerance) {
  std::sort(found.begin(), found.end(),
            [](const BoundaryVertex& a, const BoundaryVertex& b) { return a.at[0] < b.at[0]; });
  const auto n = static_cast<index_t>(found.size());
  detail::DisjointSets groups(n);
  for (index_t i = 0; i < n; ++i)
    for (index_t j = i + 1; j < n && found[j].at[0] - found[i].at[0] <= tolerance; ++j)
      if (norm2(sub(found[j].at, found[i].at)) <= tolerance * tolerance) groups.unite(i, j);
  std::vector<index_t> slot(static_cast<std::size_t>(n), -1);
  std::vector<BoundaryVertex> out;
  for (index_t i = 0; i < n; ++i) {
    const index_t root = groups.find(i);
    if (slot[root] < 0) {
      slot[root] = static_cast<index_t>(out.size());
      out.push_back({found[root].at, {}});
    }
    auto& balls = out[slot[root]].balls;
    balls.insert(balls.end(), found[i].balls.begin(), found[i].balls.end());
  }
  for (auto& v : out) {
    std::sort(v.balls.begin(), v.balls.end());
    v.balls.erase(std::unique(v.balls.begin(), v.balls.end()), v.balls.end());
  }
  return out;
}

template <class Real>
void facet_line_as(const Vec& a, const Vec& b, const Vec& d, double wa, double wb, double wd,
                   Vec& o, Vec& n, double& h2) {
  Real u[3], v[3], m[3], vm[3], mu[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = Real(b[k]) - Real(a[k]);
    v[k] = Real(d[k]) - Real(a[k]);
  }
  const auto cross_into = [](const Real* x, const Real* y, Real* z) {
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
  };
  cross_into(u, v, m);
  cross_into(v, m, vm);
  cross_into(m, u, mu);
  const Real mm = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
  const Real alpha = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - (Real(wb) - Real(wa))) / 2;
  const Real beta = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - (Real(wd) - Real(wa))) / 2;
  Real x[3], xx = 0;
  for (int k = 0; k < 3; ++k) {
    x[k] = (alpha * vm[k] + beta * mu[k]) / mm;
    xx += x[k] * x[k];
  }
  h2 = static_cast<double>(Real(wa) - xx);
  const double len = std::sqrt(static_cast<double>(mm));
  for (int k = 0; k < 3; ++k) {
    o[k] = static_cast<double>(Real(a[k]) + x[k]);
    n[k] = static_cast<double>(m[k]) / len;
  }
}

/// The line of a triangle's power edge: its power point o (equal power to the three
/// weighted points, in their plane), unit normal n, and h2 = -power of o. In
/// quadruple precision: a triangle of close centres under big spheres (the polar
/// balls of a sample's neighbours) puts o far from it, badly conditioned in double,
/// and the copies of one boundary vertex from its triangles must agree.
bool facet_line(const Vec& a, const Vec& b, const Vec& d, double wa, double wb, double wd, Vec& o,
                Vec& n, double& h2) {
  if (norm2(cross(sub(b, a), sub(d, a))) == 0) return false;
#ifdef __SIZEOF_FLOAT128__
  facet_line_as<__float128>(a, b, d, wa, wb, wd, o, n, h2);
#else
  facet_line_as<long double>(a, b, d, wa, wb, wd, o, n, h2);
#endif
  return std::isfinite(o[0] + o[1] + o[2] + h2);
}

/// Where the power edge of each triangle of the dual shape leaves the union, read
/// off the dual shape's own flags so that the two agree exactly. Along the line of
/// the triangle's power point o and normal n the three balls' power is t^2 - h^2
/// (h^2 = -power of o), <= 0 at the power vertex of a cell in K and > 0 at one of a
/// cell outside; the power vertex of the cell beyond the facet lies further along
/// the normal pointing out of the nearer cell (local regularity). So a triangle of K
/// between two cells of K has no boundary vertex, one between a cell in K and one
/// outside has o + h n, n pointing to the outside cell, and one between two cells
/// outside has o +- h n. No position is compared with a power vertex: near-degenerate
/// cells (the polar balls of a sample all meet at it) cannot disagree with K.
template <class Tr, class Cell>
std::vector<BoundaryVertex> boundary_vertices(const Tr& tr, const std::vector<Cell>& cells,
                                              const std::vector<char>& cell_in,
                                              const std::vector<char>& facet_in) {
  std::vector<BoundaryVertex> out;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Cell c = cells[k];
    for (int i = 0; i < 4; ++i) {
      const Cell nb = c->neighbor(i);
      const auto kn = static_cast<std::size_t>(nb->info());
      if (!facet_in[4 * k + i] || kn < k || (cell_in[k] && cell_in[kn])) continue;
      const auto& p = c->vertex((i + 1) & 3)->point();
      const auto& q = c->vertex((i + 2) & 3)->point();
      const auto& r = c->vertex((i + 3) & 3)->point();
      Vec o, n;
      double h2 = 0;
      if (!facet_line(vec(p.point()), vec(q.point()), vec(r.point()), CGAL::to_double(p.weight()),
                      CGAL::to_double(q.weight()), CGAL::to_double(r.weight()), o, n, h2))
        continue;
      // n out of c: away from c's vertex opposite the facet (an exact orientation;
      // the far balls keep every facet of K off the hull, so that vertex is finite).
      if (tr.is_infinite(c->vertex(i))) continue;
      const double side = CGAL::orientation(p.point(), q.point(), r.point(),
                                            c->vertex(i)->point().point()) == CGAL::POSITIVE
                              ? -1.0
                              : 1.0;
      n = {side * n[0], side * n[1], side * n[2]};
      // On the spheres themselves (a facet that K holds only by `grow` has h = 0).
      const double h = std::sqrt(std::max(h2, 0.0));
      const std::array<index_t, 3> balls = detail::sorted_row<3>(
          {c->vertex((i + 1) & 3)->info(), c->vertex((i + 2) & 3)->info(),
           c->vertex((i + 3) & 3)->info()});
      std::vector<double> at;
      if (cell_in[k]) at = {h};
      else if (cell_in[kn]) at = {-h};
      else at = {-h, h};
      for (const double s : at)
        out.push_back({{o[0] + s * n[0], o[1] + s * n[1], o[2] + s * n[2]},
                       {balls.begin(), balls.end()}});
    }
  }
  return out;
}

/// Plane labels while clipping a tetrahedron: -1 - f is its facet opposite its
/// vertex f, u >= 0 the bisector of the cell's boundary vertex and vertex u.
struct PolyVertex {
  Vec at;
  index_t ball = -1;               ///< the tetrahedron's vertex (a ball) it is, or -1
  std::vector<index_t> planes;     ///< the labels of the planes it lies on
};

struct PolyFace {
  index_t label;
  std::vector<int> corners;
};

/// A convex polytope clipped by half-spaces one at a time, its vertices knowing
/// the planes they lie on (what names them across tetrahedra and cells).
struct Polytope {
  std::vector<PolyVertex> vertices;
  std::vector<PolyFace> faces;

  /// Keeps the side value <= 0; value[k] is the signed value at vertex k,
  /// exactly 0 for the vertices known to lie on the plane. Returns false when
  /// nothing is left.
  bool clip(const std::vector<double>& value, index_t label, const Vec& normal) {
    const auto n_old = static_cast<int>(vertices.size());
    bool any_out = false, any_in = false;
    for (int k = 0; k < n_old; ++k) {
      if (value[k] > 0) any_out = true;
      if (value[k] <= 0) any_in = true;
    }
    if (!any_in) return false;
    if (!any_out) {
      // The plane may hold a whole face (a bisector through three centres on the
      // spheres of both sites): that face is then a piece of their Voronoi face too.
      for (std::size_t f = 0, m = faces.size(); f < m; ++f) {
        const auto& corners = faces[f].corners;
        if (std::all_of(corners.begin(), corners.end(), [&](int k) { return value[k] == 0; })) {
          for (const int k : corners) vertices[k].planes.push_back(label);
          faces.push_back({label, corners});
          break;
        }
      }
      return true;
    }
    std::vector<int> on_plane;
    for (int k = 0; k < n_old; ++k)
      if (value[k] == 0) {
        vertices[k].planes.push_back(label);
        on_plane.push_back(k);
      }
    std::vector<std::pair<std::pair<int, int>, int>> cut;  // (edge, new vertex)
    const auto cut_vertex = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      for (const auto& e : cut)
        if (e.first == key) return e.second;
      const double t = value[a] / (value[a] - value[b]);
      PolyVertex v;
      for (int c = 0; c < 3; ++c)
        v.at[c] = vertices[a].at[c] + t * (vertices[b].at[c] - vertices[a].at[c]);
      for (const index_t p : vertices[a].planes)
        if (std::find(vertices[b].planes.begin(), vertices[b].planes.end(), p) !=
            vertices[b].planes.end())
          v.planes.push_back(p);
      v.planes.push_back(label);
      vertices.push_back(std::move(v));
      const int id = static_cast<int>(vertices.size()) - 1;
      cut.push_back({key, id});
      on_plane.push_back(id);
      return id;
    };
    std::vector<PolyFace> kept;
    kept.reserve(faces.size() + 1);
    for (auto& f : faces) {
      std::vector<int> out;
      const auto m = f.corners.size();
      for (std::size_t j = 0; j < m; ++j) {
        const int a = f.corners[j], b = f.corners[(j + 1) % m];
        if (value[a] <= 0) out.push_back(a);
        if ((value[a] < 0 && value[b] > 0) || (value[a] > 0 && value[b] < 0))
          out.push_back(cut_vertex(a, b));
      }
      if (out.size() >= 3) kept.push_back({f.label, std::move(out)});
    }
    if (on_plane.size() >= 3) kept.push_back({label, order_on_plane(on_plane, normal)});
    faces = std::move(kept);
    compact();
    return !faces.empty();
  }

  /// Drops the vertices no face uses (cut off), so that later planes do not see them.
  void compact() {
    std::vector<int> id(vertices.size(), -1);
    std::vector<PolyVertex> used;
    for (auto& f : faces)
      for (int& k : f.corners) {
        if (id[k] < 0) {
          id[k] = static_cast<int>(used.size());
          used.push_back(std::move(vertices[k]));
        }
        k = id[k];
      }
    vertices = std::move(used);
  }

  /// The points of a convex polygon in a plane, in angular order.
  std::vector<int> order_on_plane(std::vector<int> ids, const Vec& normal) const {
    Vec mean{0, 0, 0};
    for (const int k : ids)
      for (int c = 0; c < 3; ++c) mean[c] += vertices[k].at[c] / static_cast<double>(ids.size());
    const Vec axis = std::fabs(normal[0]) < 0.6 ? Vec{1, 0, 0} : Vec{0, 1, 0};
    const Vec e1 = cross(normal, axis), e2 = cross(normal, e1);
    std::vector<std::pair<double, int>> angle;
    for (const int k : ids) {
      const Vec d = sub(vertices[k].at, mean);
      angle.push_back({std::atan2(dot(d, e2), dot(d, e1)), k});
    }
    std::sort(angle.begin(), angle.end());
    for (std::size_t j = 0; j < ids.size(); ++j) ids[j] = angle[j].second;
    return ids;
  }
};

/// A polygon of the axis found in one tetrahedron: its corners named by the
/// planes they lie on (so that the tetrahedra sharing a corner agree on it).
struct CornerKey {
  std::vector<index_t> key;  // [number of balls, balls..., boundary vertices...]
  Vec at;
  double radius;
};

struct KeyHash {
  std::size_t operator()(const std::vector<index_t>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (const index_t x : k) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

/// The Voronoi faces of the boundary vertices inside one tetrahedron of the
/// dual shape: a walk over the Voronoi cells that meet it, each cell the
/// tetrahedron clipped by the bisectors of its Delaunay neighbours.
class TetrahedronClipper {
 public:
  TetrahedronClipper(const std::vector<BoundaryVertex>& vertices,
                     const std::vector<index_t>& offsets, const std::vector<index_t>& neighbours,
                     double size)
      : bv_(vertices), offsets_(offsets), neighbours_(neighbours), size_(size) {}

  /// `facet_side[t]`: the exact orientation of the facet opposite corner t (its
  /// other corners in ascending order) and corner t. `folded` receives the facets,
  /// as ball triples, that a tetrahedron flat in a bisector covers twice.
  void run(const std::array<index_t, 4>& balls, const std::array<Vec, 4>& corners,
           const std::array<double, 4>& squared_radii, const std::array<int, 4>& facet_side,
           index_t seed, std::vector<std::vector<CornerKey>>& polygons,
           std::vector<std::array<index_t, 3>>& folded) {
    std::vector<index_t> queue{seed}, seen{seed};
    std::vector<double> value;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const index_t v = queue[head];
      Polytope cell = tetrahedron(corners, balls);
      bool empty = false;
      for (index_t j = offsets_[v]; j < offsets_[v + 1] && !empty; ++j) {
        const index_t u = neighbours_[j];
        if (!side_values(cell, balls, squared_radii, v, u, value)) continue;
        const Vec normal = sub(bv_[u].at, bv_[v].at);
        const double scale = std::sqrt(norm2(normal));
        if (!cell.clip(value, u, {normal[0] / scale, normal[1] / scale, normal[2] / scale}))
          empty = true;
      }
      if (empty) continue;
      // The cell's corners and sides on a bisector that leaves no face in the
      // tetrahedron (its faces lie outside, the tetrahedron touches them along an
      // edge or at a corner) are pieces of the axis of lower dimension.
      // A facet of the tetrahedron on such a bisector (the sites mirror images in
      // the plane of three centres on both their spheres) is a sheet of the axis.
      for (index_t j = offsets_[v]; j < offsets_[v + 1]; ++j) {
        const index_t u = neighbours_[j];
        side_values(cell, balls, squared_radii, v, u, value);
        for (std::size_t k = 0; k < cell.vertices.size(); ++k) {
          auto& planes = cell.vertices[k].planes;
          if (value[k] == 0 && std::find(planes.begin(), planes.end(), u) == planes.end())
            planes.push_back(u);
        }
        // The whole tetrahedron in the bisector (the centres of spheres through
        // both sites are coplanar: the polar balls of one Voronoi face of the
        // samples), flat up to rounding: its facets facing one way cover that
        // quadrilateral once, those facing the other way cover it again.
        const bool flat = cell.vertices.size() == 4 &&
                          std::all_of(value.begin(), value.end(), [](double d) { return d == 0; });
        const Vec up = v < u ? sub(bv_[u].at, bv_[v].at) : sub(bv_[v].at, bv_[u].at);
        for (const PolyFace& f : cell.faces)
          if (f.label < 0 && std::all_of(f.corners.begin(), f.corners.end(),
                                         [&](int k) { return value[k] == 0; })) {
            if (flat) {
              const int t = -1 - static_cast<int>(f.label);
              std::array<int, 3> abd{};
              for (int q = 0, m = 0; q < 4; ++q)
                if (q != t) abd[m++] = q;
              const Vec normal = cross(sub(corners[abd[1]], corners[abd[0]]),
                                       sub(corners[abd[2]], corners[abd[0]]));
              if (-facet_side[t] * dot(normal, up) < 0) {
                folded.push_back(detail::sorted_row<3>({balls[abd[0]], balls[abd[1]], balls[abd[2]]}));
                continue;
              }
            }
            std::vector<CornerKey> polygon;
            for (const int k : f.corners) polygon.push_back(corner_key(cell.vertices[k], balls, v));
            polygons.push_back(std::move(polygon));
          }
      }
      for (std::size_t k = 0; k < cell.vertices.size(); ++k)
        for (const index_t p : cell.vertices[k].planes)
          if (p >= 0) {
            polygons.push_back({corner_key(cell.vertices[k], balls, v)});
            break;
          }
      for (const PolyFace& f : cell.faces)
        for (std::size_t j = 0; j < f.corners.size(); ++j) {
          const PolyVertex& a = cell.vertices[f.corners[j]];
          const PolyVertex& b = cell.vertices[f.corners[(j + 1) % f.corners.size()]];
          if (f.corners[j] > f.corners[(j + 1) % f.corners.size()]) continue;
          const bool shared = std::any_of(a.planes.begin(), a.planes.end(), [&](index_t p) {
            return p >= 0 && std::find(b.planes.begin(), b.planes.end(), p) != b.planes.end();
          });
          if (shared) polygons.push_back({corner_key(a, balls, v), corner_key(b, balls, v)});
        }
      for (const PolyFace& f : cell.faces) {
        if (f.label < 0) continue;
        if (std::find(seen.begin(), seen.end(), f.label) == seen.end()) {
          seen.push_back(f.label);
          queue.push_back(f.label);
        }
        if (v > f.label) continue;
        std::vector<CornerKey> polygon;
        for (const int k : f.corners) polygon.push_back(corner_key(cell.vertices[k], balls, v));
        polygons.push_back(std::move(polygon));
      }
    }
  }

 private:
  /// The side of every corner of `cell` from the bisector of sites v and u
  /// (|x - v|^2 - |x - u|^2, exactly 0 for a centre on both sites' spheres, and
  /// within rounding of the construction, ~1e-13 of the size, called 0 too).
  /// Returns whether any is > 0 (the plane cuts the cell).
  bool side_values(const Polytope& cell, const std::array<index_t, 4>& balls,
                   const std::array<double, 4>& squared_radii, index_t v, index_t u,
                   std::vector<double>& value) const {
    const Vec& pv = bv_[v].at;
    const Vec& pu = bv_[u].at;
    const double noise = on_plane * std::sqrt(norm2(sub(pu, pv))) * size_;
    value.resize(cell.vertices.size());
    bool cuts = false;
    for (std::size_t k = 0; k < cell.vertices.size(); ++k) {
      const PolyVertex& x = cell.vertices[k];
      double d;
      if (x.ball >= 0 && on_sphere_of(bv_[v], x.ball) && on_sphere_of(bv_[u], x.ball)) {
        d = 0;
      } else if (x.ball >= 0) {
        const double r2 = squared_radii[local(balls, x.ball)];
        d = (on_sphere_of(bv_[v], x.ball) ? r2 : norm2(sub(x.at, pv))) -
            (on_sphere_of(bv_[u], x.ball) ? r2 : norm2(sub(x.at, pu)));
      } else {
        d = norm2(sub(x.at, pv)) - norm2(sub(x.at, pu));
      }
      if (std::fabs(d) <= noise) d = 0;
      value[k] = d;
      if (d > 0) cuts = true;
    }
    return cuts;
  }

  static int local(const std::array<index_t, 4>& balls, index_t ball) {
    for (int t = 0; t < 4; ++t)
      if (balls[t] == ball) return t;
    return 0;
  }

  static Polytope tetrahedron(const std::array<Vec, 4>& corners,
                              const std::array<index_t, 4>& balls) {
    Polytope p;
    for (int t = 0; t < 4; ++t) {
      PolyVertex v;
      v.at = corners[t];
      v.ball = balls[t];
      for (int f = 0; f < 4; ++f)
        if (f != t) v.planes.push_back(-1 - f);
      p.vertices.push_back(std::move(v));
    }
    for (int f = 0; f < 4; ++f) {
      PolyFace face{-1 - f, {}};
      for (int t = 0; t < 4; ++t)
        if (t != f) face.corners.push_back(t);
      p.faces.push_back(std::move(face));
    }
    return p;
  }

  /// A corner's name: a ball when it is a vertex of the tetrahedron; otherwise
  /// the balls of the tetrahedron's faces it lies on (an edge: 2, a facet: 3,
  /// inside: none) and the boundary vertices whose bisectors it lies on.
  CornerKey corner_key(const PolyVertex& x, const std::array<index_t, 4>& balls,
                       index_t cell) const {
    CornerKey out;
    out.at = x.at;
    if (x.ball >= 0) {
      out.key = {1, x.ball};
      out.radius = std::sqrt(norm2(sub(x.at, bv_[cell].at)));
      return out;
    }
    std::array<int, 4> facets_on{0, 0, 0, 0};
    int n_facets = 0;
    std::vector<index_t> sites{cell};
    for (const index_t p : x.planes) {
      if (p < 0) {
        facets_on[-1 - p] = 1;
        ++n_facets;
      } else {
        sites.push_back(p);
      }
    }
    std::vector<index_t> on;  // balls on every facet it lies on
    if (n_facets > 0)
      for (int t = 0; t < 4; ++t)
        if (!facets_on[t]) on.push_back(balls[t]);
    std::sort(on.begin(), on.end());
    std::sort(sites.begin(), sites.end());
    sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
    out.key.push_back(static_cast<index_t>(on.size()));
    out.key.insert(out.key.end(), on.begin(), on.end());
    out.key.insert(out.key.end(), sites.begin(), sites.end());
    out.radius = std::sqrt(norm2(sub(x.at, bv_[cell].at)));
    return out;
  }

  const std::vector<BoundaryVertex>& bv_;
  const std::vector<index_t>& offsets_;
  const std::vector<index_t>& neighbours_;
  double size_;
};

/// Collects the complex: corners merged by name, then by position (a corner named
/// differently from two cells: one that lies on more planes than it needs, such as
/// a Voronoi vertex on a facet), polygons once each, their sides and fans.
class Assembler {
 public:
  explicit Assembler(UnionMedialAxis& out) : out_(out) {}

  index_t corner(const std::vector<index_t>& key, const Vec& at, double radius) {
    const auto [it, fresh] = ids_.emplace(key, static_cast<index_t>(at_.size()));
    if (fresh) {
      at_.push_back(at);
      radius_.push_back(radius);
    }
    return it->second;
  }

  void polygon(std::vector<index_t> ids) { polygons_.push_back(std::move(ids)); }
  /// A facet (three corners) covered twice by a flat tetrahedron: dropped wherever found.
  void fold(const std::array<index_t, 3>& ids) { folded_.push_back(ids); }
  void bare_edge(index_t a, index_t b) { bare_.push_back(pair(a, b)); }

  /// Merges the corners closer than `tolerance`, then writes the complex.
  void finish(double tolerance) {
    const auto n = static_cast<index_t>(at_.size());
    std::vector<index_t> order(static_cast<std::size_t>(n));
    for (index_t k = 0; k < n; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](index_t a, index_t b) { return at_[a][0] < at_[b][0]; });
    detail::DisjointSets groups(n);
    for (index_t i = 0; i < n; ++i)
      for (index_t j = i + 1; j < n && at_[order[j]][0] - at_[order[i]][0] <= tolerance; ++j)
        if (norm2(sub(at_[order[j]], at_[order[i]])) <= tolerance * tolerance)
          groups.unite(order[i], order[j]);
    std::vector<index_t> id(static_cast<std::size_t>(n), -1);
    for (index_t k = 0; k < n; ++k) {
      const index_t root = groups.find(k);
      if (id[root] < 0) {
        id[root] = out_.points.rows;
        out_.points.push_row({at_[root][0], at_[root][1], at_[root][2]});
        out_.radii.push_back(radius_[root]);
      }
      id[k] = id[root];
    }
    // Folded facets, and their sides as bare edges (a flat tetrahedron's second
    // diagonal); a side some kept polygon has stays, as that polygon's.
    std::unordered_set<std::vector<index_t>, KeyHash> folded;
    std::vector<std::array<index_t, 2>> folded_sides;
    for (const auto& f : folded_) {
      std::vector<index_t> ids{id[f[0]], id[f[1]], id[f[2]]};
      std::sort(ids.begin(), ids.end());
      folded_sides.push_back({ids[0], ids[1]});
      folded_sides.push_back({ids[0], ids[2]});
      folded_sides.push_back({ids[1], ids[2]});
      folded.insert(std::move(ids));
    }
    std::sort(folded_sides.begin(), folded_sides.end());
    std::unordered_set<std::vector<index_t>, KeyHash> seen;
    std::vector<std::array<index_t, 2>> edges, sides;
    for (const auto& raw : polygons_) {
      // Merged corners may repeat (a sliver side): drop the repeats, and the
      // polygons left with fewer than three corners (slivers).
      std::vector<index_t> clean;
      for (const index_t k : raw)
        if (std::find(clean.begin(), clean.end(), id[k]) == clean.end()) clean.push_back(id[k]);
      if (clean.size() < 3) continue;
      // A Voronoi face on a facet shared by two tetrahedra comes from both: keep one.
      std::vector<index_t> corners = clean;
      std::sort(corners.begin(), corners.end());
      if (folded.count(corners) > 0) continue;
      if (!seen.insert(std::move(corners)).second) continue;
      out_.polygon_indices.insert(out_.polygon_indices.end(), clean.begin(), clean.end());
      out_.polygon_offsets.push_back(static_cast<index_t>(out_.polygon_indices.size()));
      for (std::size_t j = 0; j < clean.size(); ++j)
        sides.push_back(pair(clean[j], clean[(j + 1) % clean.size()]));
      for (std::size_t j = 1; j + 1 < clean.size(); ++j) {
        out_.triangles.push_row({clean[0], clean[j], clean[j + 1]});
        if (j > 1) edges.push_back(pair(clean[0], clean[j]));
      }
    }
    for (const auto& e : bare_) {
      const auto side = pair(id[e[0]], id[e[1]]);
      if (side[0] != side[1] &&
          !std::binary_search(folded_sides.begin(), folded_sides.end(), side))
        sides.push_back(side);
    }
    std::sort(sides.begin(), sides.end());
    sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
    out_.n_sides = static_cast<index_t>(sides.size());
    edges.insert(edges.end(), sides.begin(), sides.end());
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const auto& e : edges) out_.edges.push_row(e);
    out_.vertices.resize(static_cast<std::size_t>(out_.points.rows));
    for (index_t k = 0; k < out_.points.rows; ++k) out_.vertices[k] = k;
  }

 private:
  static std::array<index_t, 2> pair(index_t a, index_t b) {
    return {std::min(a, b), std::max(a, b)};
  }

  UnionMedialAxis& out_;
  std::unordered_map<std::vector<index_t>, index_t, KeyHash> ids_;
  std::vector<Vec> at_;
  std::vector<double> radius_;
  std::vector<std::vector<index_t>> polygons_;
  std::vector<std::array<index_t, 2>> bare_;
  std::vector<std::array<index_t, 3>> folded_;
};

}  // namespace

UnionMedialAxis union_medial_axis(const BallsView& balls) {
  check_balls(balls);
  UnionMedialAxis out;
  out.polygon_offsets.push_back(0);
  const index_t n = balls.n();
  if (n == 0) return out;
  const double* c = balls.centers.data;
  const double* radii = balls.radii.data;

  // Four weightless balls far outside, at the corners of a regular
  // tetrahedron: the triangulation spans 3-D for any input, and their power
  // planes lie beyond every ball, so the dual shape of the input is unchanged.
  Vec lower{HUGE_VAL, HUGE_VAL, HUGE_VAL}, upper{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double max_r = 0;
  for (index_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      lower[a] = std::min(lower[a], c[3 * i + a]);
      upper[a] = std::max(upper[a], c[3 * i + a]);
    }
    max_r = std::max(max_r, radii[i]);
  }
  const double extent = std::sqrt(norm2(sub(upper, lower)));
  double far = 8 * (extent + 2 * max_r);
  if (!(far > 0)) far = 1;
  std::vector<double> points(c, c + 3 * n);
  std::vector<double> weights(static_cast<std::size_t>(n + 4), 0.0);
  for (index_t i = 0; i < n; ++i) weights[i] = radii[i] * radii[i];
  const int signs[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (const auto& s : signs)
    for (int a = 0; a < 3; ++a) points.push_back((lower[a] + upper[a]) / 2 + far * s[a]);
  const PointsView all = points_view(points.data(), n + 4, 3);

  const int threads = detail::triangulation_threads(n, 0);
  return detail::with_triangulation_3<detail::Regular3, detail::Regular3Parallel>(
      all, weights.data(), threads, [&](auto& rt) {
        // K with every weight grown by `grow`, far below any feature: where spheres
        // meet many at one point (the polar balls of a sample all pass through it)
        // the cells there have power within rounding of 0, and this counts them all
        // in, as if the point were exact; the boundary vertices follow K's flags.
        const double grow = power_tolerance * (extent + 2 * max_r) * (extent + 2 * max_r);
        auto alpha = detail::alpha_complex_at_zero(rt, n + 4, grow);
        const SimplicialComplex& k = alpha.complex;
        Assembler assembly(out);
        const auto center = [&](index_t ball) {
          return assembly.corner({1, ball}, {c[3 * ball], c[3 * ball + 1], c[3 * ball + 2]},
                                 radii[ball]);
        };

        // Part 1: the simplices of K that are faces of nothing in K but not tetrahedra.
        std::vector<std::array<index_t, 2>> edges_of_triangles;
        for (index_t t = 0; t < k.triangles.rows; ++t) {
          const index_t* r = k.triangles.row(t);
          edges_of_triangles.push_back({r[0], r[1]});
          edges_of_triangles.push_back({r[0], r[2]});
          edges_of_triangles.push_back({r[1], r[2]});
        }
        std::sort(edges_of_triangles.begin(), edges_of_triangles.end());
        std::vector<char> on_edge(static_cast<std::size_t>(n + 4), 0);
        for (index_t e = 0; e < k.edges.rows; ++e) {
          const index_t* r = k.edges.row(e);
          on_edge[r[0]] = on_edge[r[1]] = 1;
          if (!std::binary_search(edges_of_triangles.begin(), edges_of_triangles.end(),
                                  std::array<index_t, 2>{r[0], r[1]}))
            assembly.bare_edge(center(r[0]), center(r[1]));
        }
        for (const index_t v : k.vertices)
          if (v < n && !on_edge[v]) center(v);
        const auto& cells = alpha.cells;
        for (std::size_t ci = 0; ci < cells.size(); ++ci)
          for (int i = 0; i < 4; ++i) {
            const auto nb = cells[ci]->neighbor(i);
            const auto cn = static_cast<std::size_t>(nb->info());
            if (!alpha.facet_in[4 * ci + i] || cn < ci || alpha.cell_in[ci] || alpha.cell_in[cn])
              continue;
            assembly.polygon({center(cells[ci]->vertex((i + 1) & 3)->info()),
                              center(cells[ci]->vertex((i + 2) & 3)->info()),
                              center(cells[ci]->vertex((i + 3) & 3)->info())});
          }

        // Part 2: the Voronoi diagram of the boundary vertices inside K's tetrahedra.
        std::vector<index_t> tets;
        for (std::size_t ci = 0; ci < cells.size(); ++ci)
          if (alpha.cell_in[ci]) tets.push_back(static_cast<index_t>(ci));
        if (!tets.empty()) {
          const std::vector<BoundaryVertex> bv = merge_coincident(
              boundary_vertices(rt, cells, alpha.cell_in, alpha.facet_in),
              coincident * (extent + 2 * max_r));
          detail::Delaunay3 dt;
          std::vector<std::pair<detail::Kernel::Point_3, index_t>> sites;
          sites.reserve(bv.size());
          for (std::size_t j = 0; j < bv.size(); ++j)
            sites.push_back({{bv[j].at[0], bv[j].at[1], bv[j].at[2]}, static_cast<index_t>(j)});
          dt.insert(sites.begin(), sites.end());
          // Delaunay neighbours per boundary vertex (a repeated point: its twin's).
          std::vector<index_t> offsets(bv.size() + 1, 0), neighbours;
          std::vector<std::vector<index_t>> adjacent(bv.size());
          for (auto v : dt.finite_vertex_handles()) {
            std::vector<typename detail::Delaunay3::Vertex_handle> around;
            dt.finite_adjacent_vertices(v, std::back_inserter(around));
            for (auto u : around) adjacent[v->info()].push_back(u->info());
          }
          for (std::size_t j = 0; j < bv.size(); ++j) {
            neighbours.insert(neighbours.end(), adjacent[j].begin(), adjacent[j].end());
            offsets[j + 1] = static_cast<index_t>(neighbours.size());
          }
          // Seeds (the site nearest each tetrahedron's centroid), in the cells' order.
          std::vector<index_t> seeds(tets.size());
          typename detail::Delaunay3::Vertex_handle hint;
          std::vector<std::array<index_t, 4>> tet_balls(tets.size());
          std::vector<std::array<Vec, 4>> tet_corners(tets.size());
          std::vector<std::array<double, 4>> tet_squared_radii(tets.size());
          std::vector<std::array<int, 4>> tet_facet_side(tets.size());
          for (std::size_t t = 0; t < tets.size(); ++t) {
            const auto cell = cells[tets[t]];
            for (int f = 0; f < 4; ++f) {
              std::array<const detail::Kernel::Point_3*, 3> abd{};
              for (int q = 0, m = 0; q < 4; ++q)
                if (q != f) abd[m++] = &cell->vertex(q)->point().point();
              tet_facet_side[t][f] =
                  CGAL::orientation(*abd[0], *abd[1], *abd[2], cell->vertex(f)->point().point()) ==
                          CGAL::POSITIVE
                      ? 1
                      : -1;
            }
            Vec mean{0, 0, 0};
            for (int j = 0; j < 4; ++j) {
              const index_t b = cell->vertex(j)->info();
              tet_balls[t][j] = b;
              tet_corners[t][j] = {c[3 * b], c[3 * b + 1], c[3 * b + 2]};
              tet_squared_radii[t][j] = radii[b] * radii[b];
              for (int a = 0; a < 3; ++a) mean[a] += tet_corners[t][j][a] / 4;
            }
            hint = dt.nearest_vertex({mean[0], mean[1], mean[2]},
                                    hint == nullptr ? typename detail::Delaunay3::Cell_handle()
                                                    : hint->cell());
            seeds[t] = hint->info();
          }
          const auto n_tets = static_cast<index_t>(tets.size());
          const int workers = detail::worker_count(n_tets, index_t{1} << 10);
          std::vector<std::vector<std::vector<CornerKey>>> found(static_cast<std::size_t>(workers));
          std::vector<std::vector<std::array<index_t, 3>>> folded(static_cast<std::size_t>(workers));
          detail::parallel_for(n_tets, workers, [&](int w, index_t begin, index_t end) {
            const detail::CancelPoll cancel;
            TetrahedronClipper clipper(bv, offsets, neighbours, extent + 2 * max_r);
            for (index_t t = begin; t < end; ++t) {
              cancel.every(t - begin);
              clipper.run(tet_balls[t], tet_corners[t], tet_squared_radii[t], tet_facet_side[t],
                          seeds[t], found[w], folded[w]);
            }
          });
          detail::check_cancelled();
          for (const auto& part : folded)
            for (const auto& f : part) assembly.fold({center(f[0]), center(f[1]), center(f[2])});
          for (const auto& part : found)
            for (const auto& polygon : part) {
              std::vector<index_t> ids;
              for (const CornerKey& corner : polygon)
                ids.push_back(corner.key[0] == 1 && corner.key.size() == 2
                                  ? center(corner.key[1])
                                  : assembly.corner(corner.key, corner.at, corner.radius));
              if (ids.size() == 2) assembly.bare_edge(ids[0], ids[1]);
              else if (ids.size() > 2) assembly.polygon(std::move(ids));
            }
        }
        assembly.finish(merge_distance * (extent + 2 * max_r));
        return std::move(out);
      });
}

}  // namespace shapequery
