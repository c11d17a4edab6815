#include "shapequery/contains.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/internal/Side_of_triangle_mesh/Point_inside_vertical_ray_cast.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <boost/iterator/counting_iterator.hpp>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "detail/geometry.hpp"
#include "detail/inside_test.hpp"
#include "detail/kernel.hpp"
#include "detail/parallel.hpp"
#include "detail/vertex_links.hpp"
#include "detail/winding_tree.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {
namespace detail {
namespace {

// The ray-triangle predicates are exact (filtered), which is all the parity
// test needs; it constructs nothing.
using K = Kernel;

struct Soup {  // triangles over a vertex array
  const double* vertices;
  const index_t* triangles;
};

/// An AABB primitive that is a triangle index into shared arrays (the caller's
/// when the mesh is a triangle mesh): no copy of the geometry.
struct TrianglePrimitive {
  using Id = index_t;
  using Point = K::Point_3;
  using Datum = K::Triangle_3;
  using Shared_data = const Soup*;

  Id id_ = 0;
  TrianglePrimitive() = default;
  TrianglePrimitive(boost::counting_iterator<index_t> it, const Soup*) : id_(*it) {}
  Id id() const { return id_; }
  static Shared_data construct_shared_data(const Soup* soup) { return soup; }
  static Point point(const Soup* s, index_t v) {
    const double* p = s->vertices + 3 * v;
    return Point(p[0], p[1], p[2]);
  }
  Datum datum(Shared_data s) const {
    const index_t* t = s->triangles + 3 * id_;
    return Datum(point(s, t[0]), point(s, t[1]), point(s, t[2]));
  }
  Point reference_point(Shared_data s) const { return point(s, s->triangles[3 * id_]); }
};

using Traits = CGAL::AABB_traits<K, TrianglePrimitive>;
using Tree = CGAL::AABB_tree<Traits>;

inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline std::uint64_t undirected(index_t a, index_t b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return mix(mix(lo) + hi);
}

struct FloatBox {
  float x0, x1, y0, y1, z1;  // min x, max x, min y, max y, max z
};
// The float next to f towards -inf (down) or +inf (up), for finite or
// infinite f that is not the end of its direction (a rounded double never is).
inline float step(float f, bool towards_minus) {
  if (f == 0) return towards_minus ? -std::numeric_limits<float>::denorm_min()
                                   : std::numeric_limits<float>::denorm_min();
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits += ((f > 0) == towards_minus) ? std::uint32_t(-1) : 1u;  // magnitude down or up
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
inline float down(double x) {  // the largest float <= x
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? step(f, true) : f;
}
inline float up(double x) {  // the smallest float >= x
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? step(f, false) : f;
}

/// A static filter in front of CGAL::collinear: true when a component of the
/// cross product (b - a) x (c - a), evaluated in doubles, is certainly not
/// zero (its magnitude beats a bound on the rounding error of the two
/// differences and the products: 3 units of roundoff per product, with a wide
/// margin, and an absolute floor against underflow).
inline bool surely_not_collinear(const double* a, const double* b, const double* c) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double p = u[j] * v[k], q = u[k] * v[j];
    const double bound = 16 * eps * (std::fabs(p) + std::fabs(q));
    if (std::fabs(p - q) > bound && std::fabs(p - q) > 1e-280) return true;
  }
  return false;
}

}  // namespace

struct InsideTest::Impl {
  Triangles fan;                    // the mesh's triangles (polygons fanned)
  std::vector<index_t> triangles;   // the proper ones, when some are not
  Soup soup{};
  index_t n = 0;
  double box[6] = {0, 0, 0, 0, 0, 0};
  bool empty = true;
  // A uniform grid over the xy extent; each cell lists the triangles whose
  // xy bounding box meets it: a vertical ray's candidates.
  index_t gx = 1, gy = 1;
  double inv_x = 0, inv_y = 0;
  std::vector<index_t> cell_first;
  std::vector<std::uint32_t> cell_triangles;  // triangle ids (fewer than 2^32, checked)
  // Every proper triangle's bounding box in floats rounded outward: the
  // queries' conservative rejection test reads one short row instead of
  // gathering three vertices, and the grid is built from it.
  std::unique_ptr<FloatBox[]> boxes;  // every proper triangle's is written
  // The fallback for rays through an edge or a vertex: CGAL's ray cast over
  // an AABB tree, built the first time one is needed.
  mutable std::once_flag tree_once;
  mutable Tree tree;

  K::Point_3 point(index_t v) const { return TrianglePrimitive::point(&soup, v); }
  index_t cell_x(double x) const {
    return std::min(gx - 1, std::max<index_t>(0, static_cast<index_t>((x - box[0]) * inv_x)));
  }
  index_t cell_y(double y) const {
    return std::min(gy - 1, std::max<index_t>(0, static_cast<index_t>((y - box[1]) * inv_y)));
  }
  /// Parity of the crossings of the ray from p in +z: 1 inside or on the
  /// surface, 0 outside, -1 when the ray meets an edge or a vertex.
  int vertical_parity(const double* p) const;
};

InsideTest::InsideTest(const MeshView& mesh) : impl_(new Impl) {
  Impl& d = *impl_;
  d.fan = fan_triangles(mesh);
  index_t n_triangles = d.fan.count;
  d.soup = {d.fan.vertices, d.fan.indices};
  // Triangles whose corners are collinear (exactly) are segments on the
  // surface of the others: they add no crossing, and the ray-triangle test
  // wants proper triangles. Only they are left out.
  std::vector<char> flat(static_cast<std::size_t>(n_triangles), 0);
  d.boxes.reset(new FloatBox[static_cast<std::size_t>(n_triangles)]);
  const int flat_workers = worker_count(n_triangles);
  std::vector<index_t> flat_count(static_cast<std::size_t>(flat_workers), 0);
  std::vector<std::array<double, 6>> boxes(static_cast<std::size_t>(flat_workers),
                                           {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL});
  parallel_for(n_triangles, flat_workers, [&](int w, index_t begin, index_t end) {
    // Worker-local sums (the shared vectors' entries share cache lines).
    std::array<double, 6> box = boxes[w];
    index_t n_flat_here = 0;
    for (index_t t = begin; t < end; ++t) {
#if defined(__GNUC__) || defined(__clang__)
      if (t + 16 < end)  // the corners are gathered from all over: keep fetches in flight
        for (int k = 0; k < 3; ++k) {
          const double* row = d.soup.vertices + 3 * d.soup.triangles[3 * (t + 16) + k];
          __builtin_prefetch(row);
          __builtin_prefetch(row + 2);
        }
#endif
      const index_t* c = d.soup.triangles + 3 * t;
      flat[t] = !surely_not_collinear(d.soup.vertices + 3 * c[0], d.soup.vertices + 3 * c[1],
                                      d.soup.vertices + 3 * c[2]) &&
                CGAL::collinear(d.point(c[0]), d.point(c[1]), d.point(c[2]));
      n_flat_here += flat[t];
      if (flat[t]) continue;
      double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (int k = 0; k < 3; ++k) {
        const double* v = d.soup.vertices + 3 * c[k];
        for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
      }
      for (int i = 0; i < 3; ++i) box[i] = std::min(box[i], lo[i]), box[3 + i] = std::max(box[3 + i], hi[i]);
      d.boxes[t] = {down(lo[0]), up(hi[0]), down(lo[1]), up(hi[1]), up(hi[2])};
    }
    boxes[w] = box;
    flat_count[w] = n_flat_here;
  });
  index_t n_flat = 0;
  for (index_t c : flat_count) n_flat += c;
  if (n_flat > 0) {
    std::vector<index_t> proper;
    proper.reserve(static_cast<std::size_t>(n_triangles - n_flat));
    for (index_t t = 0; t < n_triangles; ++t)
      if (!flat[t]) proper.push_back(t);
    std::vector<index_t> kept;
    kept.reserve(3 * proper.size());
    for (index_t t : proper) kept.insert(kept.end(), d.soup.triangles + 3 * t, d.soup.triangles + 3 * t + 3);
    for (std::size_t i = 0; i < proper.size(); ++i) d.boxes[i] = d.boxes[proper[i]];
    d.triangles = std::move(kept);
    d.soup.triangles = d.triangles.data();
    n_triangles = static_cast<index_t>(proper.size());
  }
  d.n = n_triangles;
  if (n_triangles == 0) return;
  d.empty = false;
  for (int i = 0; i < 3; ++i) d.box[i] = HUGE_VAL, d.box[3 + i] = -HUGE_VAL;
  for (const auto& box : boxes)  // of the proper triangles
    for (int i = 0; i < 3; ++i) d.box[i] = std::min(d.box[i], box[i]), d.box[3 + i] = std::max(d.box[3 + i], box[3 + i]);
  // A cell per four triangles, shaped like the xy extent (finer grids list
  // each triangle in more cells: the build then costs more than it saves).
  if (n_triangles > static_cast<index_t>(UINT32_MAX))
    throw NotSupported("contains: more than 2^32 triangles");
  const double lx = d.box[3] - d.box[0], ly = d.box[4] - d.box[1];
  const double cells = std::max(1.0, static_cast<double>(n_triangles) / 4);
  if (lx > 0 && ly > 0) {
    d.gx = std::max<index_t>(1, static_cast<index_t>(std::sqrt(cells * lx / ly)));
    d.gy = std::max<index_t>(1, static_cast<index_t>(cells / static_cast<double>(d.gx)));
  } else if (lx > 0) {
    d.gx = std::max<index_t>(1, static_cast<index_t>(std::sqrt(cells)));
  } else if (ly > 0) {
    d.gy = std::max<index_t>(1, static_cast<index_t>(std::sqrt(cells)));
  }
  d.gx = std::min<index_t>(d.gx, 1 << 14);
  d.gy = std::min<index_t>(d.gy, 1 << 14);
  d.inv_x = lx > 0 ? static_cast<double>(d.gx) / lx : 0;
  d.inv_y = ly > 0 ? static_cast<double>(d.gy) / ly : 0;
  // The cells of a triangle's outward-rounded box: a superset of those of
  // its exact one (extra candidates are rejected exactly), read in order.
  const auto cell_range = [&](index_t t, index_t r[4]) {
    // (Clamped to the exact box first: a float bound may be infinite.)
    const FloatBox& b = d.boxes[t];
    r[0] = d.cell_x(std::max<double>(b.x0, d.box[0]));
    r[1] = d.cell_x(std::min<double>(b.x1, d.box[3]));
    r[2] = d.cell_y(std::max<double>(b.y0, d.box[1]));
    r[3] = d.cell_y(std::min<double>(b.y1, d.box[4]));
  };
  // The (cell, triangle) pairs, grouped by cell on all cores.
  CountingSort<index_t> by_cell(n_triangles, worker_count(n_triangles), d.gx * d.gy,
                                [&](int, index_t begin, index_t end, index_t* count) {
                                  index_t r[4];
                                  for (index_t t = begin; t < end; ++t) {
                                    cell_range(t, r);
                                    for (index_t iy = r[2]; iy <= r[3]; ++iy)
                                      for (index_t ix = r[0]; ix <= r[1]; ++ix)
                                        ++count[iy * d.gx + ix];
                                  }
                                });
  d.cell_triangles.resize(static_cast<std::size_t>(by_cell.total()));
  by_cell.place([&](int, index_t begin, index_t end, index_t* next) {
    index_t r[4];
    for (index_t t = begin; t < end; ++t) {
      cell_range(t, r);
      for (index_t iy = r[2]; iy <= r[3]; ++iy)
        for (index_t ix = r[0]; ix <= r[1]; ++ix)
          d.cell_triangles[next[iy * d.gx + ix]++] = static_cast<std::uint32_t>(t);
    }
  });
  d.cell_first = std::move(by_cell.starts());
}

int InsideTest::Impl::vertical_parity(const double* p) const {
  const index_t cell = cell_y(p[1]) * gx + cell_x(p[0]);
  const K::Point_2 q(p[0], p[1]);
  const K::Point_3 q3(p[0], p[1], p[2]);
  int parity = 0;
  for (index_t i = cell_first[cell]; i < cell_first[cell + 1]; ++i) {
    const std::uint32_t t = cell_triangles[i];
    // Safe rejections against the outward-rounded box: the projection's
    // bounding box, and a triangle wholly below the point (the ray goes up).
    const FloatBox& box = boxes[t];
    if (p[0] < box.x0 || p[0] > box.x1 || p[1] < box.y0 || p[1] > box.y1 || p[2] > box.z1)
      continue;
    const index_t* c = soup.triangles + 3 * static_cast<index_t>(t);
    const double* a = soup.vertices + 3 * c[0];
    const double* b = soup.vertices + 3 * c[1];
    const double* e = soup.vertices + 3 * c[2];
    if (p[0] < std::min({a[0], b[0], e[0]}) || p[0] > std::max({a[0], b[0], e[0]}) ||
        p[1] < std::min({a[1], b[1], e[1]}) || p[1] > std::max({a[1], b[1], e[1]}) ||
        p[2] > std::max({a[2], b[2], e[2]}))
      continue;
    K::Point_2 pa(a[0], a[1]), pb(b[0], b[1]), pc(e[0], e[1]);
    K::Point_3 A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), C(e[0], e[1], e[2]);
    const CGAL::Orientation o = CGAL::orientation(pa, pb, pc);
    if (o == CGAL::COLLINEAR) {  // a vertical triangle: met only along its projection
      const K::Point_2& other = pa != pb ? pb : pc;
      if (CGAL::orientation(pa, other, q) == CGAL::COLLINEAR) return -1;
      continue;
    }
    if (o == CGAL::NEGATIVE) std::swap(pb, pc), std::swap(B, C);
    const CGAL::Orientation o0 = CGAL::orientation(pa, pb, q);
    if (o0 == CGAL::NEGATIVE) continue;
    const CGAL::Orientation o1 = CGAL::orientation(pb, pc, q);
    if (o1 == CGAL::NEGATIVE) continue;
    const CGAL::Orientation o2 = CGAL::orientation(pc, pa, q);
    if (o2 == CGAL::NEGATIVE) continue;
    if (o0 == CGAL::COLLINEAR || o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR) return -1;
    // q projects strictly inside; (A, B, C) now faces +z
    const CGAL::Orientation side = CGAL::orientation(A, B, C, q3);
    if (side == CGAL::COPLANAR) return 1;  // on the surface
    if (side == CGAL::NEGATIVE) parity ^= 1;  // below the triangle: the ray crosses it
  }
  return parity;
}

InsideTest::~InsideTest() = default;

index_t InsideTest::locality_key(const double* p) const {
  const Impl& d = *impl_;
  return d.empty ? 0 : d.cell_y(p[1]) * d.gx + d.cell_x(p[0]);
}
index_t InsideTest::locality_keys() const { return impl_->empty ? 1 : impl_->gx * impl_->gy; }

const double* InsideTest::bbox() const { return impl_->box; }

bool InsideTest::operator()(const double* p) const {
  const Impl& d = *impl_;
  if (d.empty) return false;
  for (int i = 0; i < 3; ++i)
    if (p[i] < d.box[i] || p[i] > d.box[3 + i]) return false;
  const int parity = d.vertical_parity(p);
  if (parity >= 0) return parity == 1;
  // The ray cast of CGAL's Side_of_triangle_mesh (a vertical ray first, then
  // seeded random ones while a ray meets an edge or vertex), over our tree.
  std::call_once(d.tree_once, [&] {
    d.tree.rebuild(boost::counting_iterator<index_t>(0), boost::counting_iterator<index_t>(d.n),
                   static_cast<const Soup*>(&d.soup));  // inserts and builds
  });
  const CGAL::Bounded_side side =
      CGAL::internal::Point_inside_vertical_ray_cast<K, Tree>()(K::Point_3(p[0], p[1], p[2]), d.tree);
  return side != CGAL::ON_UNBOUNDED_SIDE;
}

bool has_even_edges(const MeshView& mesh) {
  const int workers = worker_count(mesh.n_faces);
  std::vector<std::uint64_t> prints(static_cast<std::size_t>(workers), 0);
  parallel_for(mesh.n_faces, workers, [&](int w, index_t begin, index_t end) {
    std::uint64_t print = 0;
    visit_face_indices(mesh, begin, end, [&](index_t, index_t, const index_t* face, auto size) {
      const index_t k = size;
      for (index_t i = 0; i < k; ++i) print ^= undirected(face[i], face[i + 1 < k ? i + 1 : 0]);
    });
    prints[w] = print;
  });
  std::uint64_t print = 0;
  for (std::uint64_t p : prints) print ^= p;
  return print == 0 && mesh.n_faces > 0;
}

void require_even_edges(const MeshView& mesh) {
  if (has_even_edges(mesh)) return;
  if (mesh.n_faces == 0) throw NotClosed("mesh is not closed: it has no faces");
  const VertexLinks links = vertex_links(mesh);
  std::string why = std::to_string(links.boundary_edges) + " boundary edge" +
                    (links.boundary_edges == 1 ? "" : "s");
  if (links.non_manifold_edges)
    why += ", " + std::to_string(links.non_manifold_edges) + " non-manifold edge" +
           (links.non_manifold_edges == 1 ? "" : "s") + " (of 3 or more faces)";
  throw NotClosed("mesh is not closed: " + why +
                  " (some edge has an odd number of faces, so inside and outside are not "
                  "defined; the winding-number method answers anyway)");
}

}  // namespace detail

std::vector<std::uint8_t> contains(const MeshView& mesh, const PointsView& points,
                                   const ContainsOptions& options) {
  detail::check_mesh_layout(mesh);
  check_points(points, "points");
  if (points.dim != 3) throw InvalidInput("points must have shape (n, 3)");
  bool parity = options.method == InsideMethod::parity;
  if (parity) {
    detail::require_even_edges(mesh);
  } else if (options.method == InsideMethod::automatic) {
    parity = detail::has_even_edges(mesh);  // reads, and so checks, every index
  } else {
    check_mesh(mesh);
  }
  std::vector<std::uint8_t> inside(static_cast<std::size_t>(points.n), 0);
  if (mesh.n_faces == 0 || points.n == 0) return inside;
  if (parity) {
    const detail::InsideTest test(mesh);
    // Query in the order of the grid cells (a parallel counting sort, which
    // also copies the points into that order): neighbouring queries then read
    // the same triangles, which turns most of the random memory accesses of
    // scattered points into cache hits, and each reads its point in sequence.
    const int workers = detail::worker_count(points.n, 1024);
    std::vector<index_t> key(static_cast<std::size_t>(points.n));
    detail::CountingSort<index_t> by_cell(points.n, workers, test.locality_keys(),
                                          [&](int, index_t begin, index_t end, index_t* count) {
                                            for (index_t i = begin; i < end; ++i)
                                              ++count[key[i] = test.locality_key(points.row(i))];
                                          });
    std::vector<index_t> order(static_cast<std::size_t>(points.n));
    std::vector<double> sorted(static_cast<std::size_t>(3 * points.n));
    by_cell.place([&](int, index_t begin, index_t end, index_t* next) {
      for (index_t i = begin; i < end; ++i) {
        const index_t j = next[key[i]]++;
        order[j] = i;
        const double* p = points.row(i);
        for (int c = 0; c < 3; ++c) sorted[3 * j + c] = p[c];
      }
    });
    detail::parallel_for(points.n, workers, [&](int, index_t begin, index_t end) {
      for (index_t j = begin; j < end; ++j) inside[order[j]] = test(sorted.data() + 3 * j);
    });
  } else {
    const detail::Triangles tris = detail::fan_triangles(mesh);
    const detail::WindingTree tree(tris, options.beta);
    const std::vector<index_t> order = detail::spatial_order(points.data, points.n);
    detail::parallel_for(points.n, detail::worker_count(points.n, 256),
                         [&](int, index_t begin, index_t end) {
                           for (index_t j = begin; j < end; ++j) {
                             const index_t i = order[j];
                             inside[i] = std::fabs(tree(points.row(i))) >= 0.5;
                           }
                         });
  }
  return inside;
}

}  // namespace shapequery
