// The oriented bounding box: PCA, the heuristic searches over candidate axes
// (hull face normals, pairs of hull edges) refined by a pattern search, and
// the public function; the exact solver is in detail/obb_exact.cpp.
#include "shapequery/oriented_bounding_box.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "detail/geometry.hpp"
#include "detail/hull3.hpp"
#include "detail/obb.hpp"
#include "detail/parallel.hpp"
#include "detail/symmetric3.hpp"
#include "shapequery/error.hpp"

namespace shapequery {
namespace detail {

namespace {

// An orthonormal right-handed frame with third axis n (unit) and first axis
// along `first` projected on the plane of n.
Frame frame(const Vec3& n, const Vec3& first) {
  const Vec3 a = unit(first - dot(first, n) * n);
  return {a, cross(n, a), n};
}

Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 t = std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return unit(cross(n, t));
}

/// The points' extent along each axis of `f`, measured from pts[0] (which it
/// returns): relative to a hull point, far-off coordinates (e.g. UTM) keep their digits.
Vec3 extents_along(const std::vector<Vec3>& pts, const Frame& f, double lo[3], double hi[3]) {
  for (int k = 0; k < 3; ++k) lo[k] = HUGE_VAL, hi[k] = -HUGE_VAL;
  const Vec3 o = pts.empty() ? Vec3{} : pts[0];
  for (const Vec3& q : pts)
    for (int k = 0; k < 3; ++k) {
      const double d = dot(f[k], q - o);
      lo[k] = std::min(lo[k], d);
      hi[k] = std::max(hi[k], d);
    }
  return o;
}

double cross2(const std::array<double, 2>& o, const std::array<double, 2>& a,
              const std::array<double, 2>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}  // namespace

double box_volume(const std::vector<Vec3>& pts, const Frame& f) {
  double lo[3], hi[3];
  extents_along(pts, f, lo, hi);
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

// Andrew's monotone chain, then rotating calipers over the 2-D hull's edges.
BoxCandidate best_about(const std::vector<Vec3>& pts, const Vec3& n) {
  const Vec3 u = any_perpendicular(n), v = cross(n, u);
  std::vector<std::array<double, 2>> q(pts.size());
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    q[i] = {dot(u, pts[i]), dot(v, pts[i])};
    const double h = dot(n, pts[i]);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  std::sort(q.begin(), q.end());
  std::vector<std::array<double, 2>> h(2 * q.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], q[i]) <= 0) --k;
    h[k++] = q[i];
  }
  for (std::size_t i = q.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], q[i]) <= 0) --k;
    h[k++] = q[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  const std::size_t m = h.size();
  BoxCandidate best{frame(n, u), HUGE_VAL};
  if (m < 3) return best;
  const auto dot2 = [](const std::array<double, 2>& a, double x, double y) {
    return a[0] * x + a[1] * y;
  };
  std::size_t right = 0, top = 0, left = 0;
  bool started = false;
  double size = 0;
  for (std::size_t j = 1; j < m; ++j)
    size = std::max({size, std::abs(h[j][0] - h[0][0]), std::abs(h[j][1] - h[0][1])});
  const auto advance = [&](std::size_t& at, double x, double y, double sign) {
    for (std::size_t step = 0; step < m; ++step) {
      const std::size_t next = (at + 1) % m;
      if (sign * dot2(h[next], x, y) >= sign * dot2(h[at], x, y)) at = next;
      else break;
    }
  };
  for (std::size_t i = 0; i < m; ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % m];
    double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len = std::hypot(dx, dy);
    // an edge between near-duplicate projections has a direction of rounding
    // noise: following it would carry the calipers past their places
    if (!(len > 1e-12 * size)) continue;
    dx /= len, dy /= len;
    const double nx = -dy, ny = dx;  // inward for a counter-clockwise hull
    if (!started) {  // the first edge of positive length (near-duplicate points give empty ones)
      started = true;
      for (std::size_t j = 0; j < m; ++j) {
        if (dot2(h[j], dx, dy) > dot2(h[right], dx, dy)) right = j;
        if (dot2(h[j], nx, ny) > dot2(h[top], nx, ny)) top = j;
        if (dot2(h[j], dx, dy) < dot2(h[left], dx, dy)) left = j;
      }
    } else {
      advance(right, dx, dy, 1);
      advance(top, nx, ny, 1);
      advance(left, dx, dy, -1);
    }
    const double area = (dot2(h[right], dx, dy) - dot2(h[left], dx, dy)) *
                        (dot2(h[top], nx, ny) - dot2(a, nx, ny));
    if (area < best.volume) best = {frame(n, dx * u + dy * v), area};
  }
  best.volume *= hi - lo;
  return best;
}

namespace {

// The frame rotated about the unit vector w by the angle of cosine c and sine s
// (Rodrigues).
Frame rotate(const Frame& f, const Vec3& w, double c, double s) {
  Frame g;
  for (int k = 0; k < 3; ++k)
    g[k] = c * f[k] + s * cross(w, f[k]) + ((1 - c) * dot(w, f[k])) * w;
  return g;
}

// The points less pts[0], one array per coordinate: the differences box_volume
// takes, the same doubles, computed once for the thousands of frames a
// refinement measures, in a layout the compiler vectorises.
class CentredPoints {
 public:
  explicit CentredPoints(const std::vector<Vec3>& pts) {
    const Vec3 o = pts.empty() ? Vec3{} : pts[0];
    x_.reserve(pts.size()), y_.reserve(pts.size()), z_.reserve(pts.size());
    for (const Vec3& q : pts) x_.push_back(q.x - o.x), y_.push_back(q.y - o.y), z_.push_back(q.z - o.z);
  }
  // box_volume(pts, f), bit for bit: the same products and sums per point, and
  // the minimum and maximum do not depend on the order they are taken in.
  double box_volume(const Frame& f) const {
    constexpr std::size_t lanes = 4;
    double lo[3][lanes], hi[3][lanes];
    for (int k = 0; k < 3; ++k)
      for (std::size_t l = 0; l < lanes; ++l) lo[k][l] = HUGE_VAL, hi[k][l] = -HUGE_VAL;
    const std::size_t n = x_.size(), whole = n - n % lanes;
    const double *x = x_.data(), *y = y_.data(), *z = z_.data();
    for (std::size_t i = 0; i < whole; i += lanes)
      for (int k = 0; k < 3; ++k)
        for (std::size_t l = 0; l < lanes; ++l) {
          const double d = f[k].x * x[i + l] + f[k].y * y[i + l] + f[k].z * z[i + l];
          lo[k][l] = lo[k][l] < d ? lo[k][l] : d;
          hi[k][l] = hi[k][l] > d ? hi[k][l] : d;
        }
    for (std::size_t i = whole; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double d = f[k].x * x[i] + f[k].y * y[i] + f[k].z * z[i];
        lo[k][0] = std::min(lo[k][0], d), hi[k][0] = std::max(hi[k][0], d);
      }
    double extent[3];
    for (int k = 0; k < 3; ++k) {
      double a = lo[k][0], b = hi[k][0];
      for (std::size_t l = 1; l < lanes; ++l) a = std::min(a, lo[k][l]), b = std::max(b, hi[k][l]);
      extent[k] = b - a;
    }
    return extent[0] * extent[1] * extent[2];
  }

 private:
  std::vector<double> x_, y_, z_;
};

// Pattern search over rotations about the 26 directions of {-1, 0, 1}^3 in the
// frame's own axes (diagonal ones too: the volume has kinks where the points
// touching the box change, and axis-only steps stall on them), halving the step.
// At most `moves_per_step` moves per step size: the search ended only when no
// move gained 1e-15 of the volume, and on a needle (a tetrahedron 2.5e10 long
// and 1 wide) the valley of the volume is so narrow that at the smallest steps
// every move still gains ~3e-10 of it: 60,000 moves had not reached its end.
BoxCandidate refine(const std::vector<Vec3>& pts, BoxCandidate c) {
  constexpr int moves_per_step = 100;
  const CancelPoll cancel;
  const CentredPoints centred(pts);
  for (double step = 0.05; step > 1e-10; step *= 0.5) {
    const double cs = std::cos(step), sn = std::sin(step);
    bool improved = true;
    for (int move = 0; improved && move < moves_per_step; ++move) {
      cancel.poll();
      improved = false;
      for (int x = -1; x <= 1 && !improved; ++x)
        for (int y = -1; y <= 1 && !improved; ++y)
          for (int z = -1; z <= 1 && !improved; ++z) {
            if (!x && !y && !z) continue;
            const Vec3 w = unit(double(x) * c.axes[0] + double(y) * c.axes[1] + double(z) * c.axes[2]);
            const Frame g = rotate(c.axes, w, cs, sn);
            const double v = centred.box_volume(g);
            if (v < c.volume * (1 - 1e-15)) c = {g, v}, improved = true;
          }
    }
  }
  return c;
}

Frame pca_frame(const PointsView& points) {
  const int workers = detail::worker_count(points.n);
  std::vector<std::array<double, 9>> parts(static_cast<std::size_t>(workers));
  const double* o = points.row(0);
  detail::parallel_for(points.n, workers, [&](int w, index_t begin, index_t end) {
    std::array<double, 9> s{};  // sum x, y, z, xx, yy, zz, xy, xz, yz about point 0
    for (index_t i = begin; i < end; ++i) {
      const double* p = points.row(i);
      const double x = p[0] - o[0], y = p[1] - o[1], z = p[2] - o[2];
      s[0] += x, s[1] += y, s[2] += z;
      s[3] += x * x, s[4] += y * y, s[5] += z * z, s[6] += x * y, s[7] += x * z, s[8] += y * z;
    }
    parts[w] = s;
  });
  std::array<double, 9> s{};
  for (const auto& p : parts)
    for (int k = 0; k < 9; ++k) s[k] += p[k];
  const double n = static_cast<double>(points.n);
  const double mx = s[0] / n, my = s[1] / n, mz = s[2] / n;
  const double cov[3][3] = {{s[3] / n - mx * mx, s[6] / n - mx * my, s[7] / n - mx * mz},
                            {s[6] / n - mx * my, s[4] / n - my * my, s[8] / n - my * mz},
                            {s[7] / n - mx * mz, s[8] / n - my * mz, s[5] / n - mz * mz}};
  const auto e = detail::eigenvectors_symmetric3(cov);
  Frame f{Vec3{e[0][0], e[0][1], e[0][2]}, Vec3{e[1][0], e[1][1], e[1][2]}, Vec3{}};
  f[2] = cross(f[0], f[1]);
  return f;
}

// The exact box's axes in a fixed order, whatever family or thread found it:
// by decreasing extent (extents equal to rounding by the axes' components), each
// of the first two with its first component above rounding positive, the third
// their cross product (right-handed).
Frame canonical(const std::vector<Vec3>& pts, const Frame& f) {
  double lo[3], hi[3];
  extents_along(pts, f, lo, hi);
  std::array<std::pair<double, Vec3>, 3> axes;
  double largest = 0;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = f[k];
    const double first = std::abs(a.x) > 1e-9 ? a.x : std::abs(a.y) > 1e-9 ? a.y : a.z;
    if (first < 0) a = -1.0 * a;
    axes[k] = {hi[k] - lo[k], a};
    largest = std::max(largest, hi[k] - lo[k]);
  }
  const auto before = [&](const std::pair<double, Vec3>& a, const std::pair<double, Vec3>& b) {
    if (std::abs(a.first - b.first) > 1e-12 * largest) return a.first > b.first;
    const double da[3] = {a.second.x, a.second.y, a.second.z}, db[3] = {b.second.x, b.second.y, b.second.z};
    for (int c = 0; c < 3; ++c)
      if (std::abs(da[c] - db[c]) > 1e-9) return da[c] > db[c];
    return false;
  };
  std::sort(axes.begin(), axes.end(), before);
  return {axes[0].second, axes[1].second, cross(axes[0].second, axes[1].second)};
}

OrientedBox make_box(const std::vector<Vec3>& pts, const Frame& f) {
  OrientedBox box;
  double lo[3], hi[3];
  const Vec3 o = extents_along(pts, f, lo, hi);
  Vec3 c = o;
  box.volume = 1;
  for (int k = 0; k < 3; ++k) {
    box.extents[k] = hi[k] - lo[k];
    box.volume *= box.extents[k];
    c += (0.5 * (lo[k] + hi[k])) * f[k];
  }
  box.center = {c.x, c.y, c.z};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = f[k];
      box.axes[3 * r + k] = r == 0 ? a.x : r == 1 ? a.y : a.z;
    }
  return box;
}

}  // namespace

}  // namespace detail

namespace {

using detail::best_about;
using detail::BoxCandidate;
using detail::box_volume;
using detail::canonical;
using detail::cross;
using detail::dot;
using detail::exact_box;
using detail::Frame;
using detail::make_box;
using detail::pca_frame;
using detail::refine;
using detail::Vec3;

}  // namespace

OrientedBox oriented_bounding_box(const PointsView& points, const OrientedBoxOptions& options) {
  detail::check_full_dimensional(points, "points");
  const Frame pca = pca_frame(points);
  const detail::HullTriangles hull = detail::hull_quickhull(points);
  std::vector<Vec3> pts;
  pts.reserve(hull.vertices.size());
  for (index_t v : hull.vertices) pts.push_back(detail::position(points.data, v));
  if (options.method == BoxMethod::pca) return make_box(pts, pca);

  if (options.method == BoxMethod::exact) {
    // The face-flush boxes need no family of their own: a face-flush optimum has
    // n1 = a hull face normal (an end of the arc of each edge of that face) and,
    // by rotating calipers, a side on a silhouette edge e2 with n2 on e2's arc;
    // it is an end of the (e1, e2) family, which edge_pair evaluates.
    const BoxCandidate best = exact_box(points, hull, pts);
    return make_box(pts, canonical(pts, best.volume < HUGE_VAL ? best.axes : pca));
  }
  std::vector<BoxCandidate> candidates{{pca, box_volume(pts, pca)}};
  // Hull faces, largest first (coplanar triangles give the same normal: keep one).
  std::vector<std::pair<double, Vec3>> faces;
  for (const auto& t : hull.faces) {
    const Vec3 a = pts[t[0]];
    const double area = detail::norm(cross(pts[t[1]] - a, pts[t[2]] - a));
    const Vec3 n = detail::unit_normal(points.row(hull.vertices[t[0]]), points.row(hull.vertices[t[1]]),
                                       points.row(hull.vertices[t[2]]));
    if (detail::norm(n) > 0) faces.emplace_back(area, n);
  }
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Vec3> normals;
  for (const auto& f : faces) {
    bool seen = false;
    for (std::size_t k = normals.size() >= 8 ? normals.size() - 8 : 0; k < normals.size(); ++k)
      seen = seen || dot(normals[k], f.second) > 1 - 1e-15;
    if (!seen) normals.push_back(f.second);
  }
  const bool thorough = options.method == BoxMethod::search;
  // Each candidate axis costs a projection and a sort of the hull vertices: a
  // budget keeps large hulls (e.g. points on a sphere) from taking hours.
  const std::size_t budget = std::max<std::size_t>(64, std::size_t{20000000} / pts.size());
  const std::size_t n_faces =
      std::min(normals.size(), thorough ? budget : std::min<std::size_t>(64, budget));
  std::vector<Vec3> axes(normals.begin(), normals.begin() + static_cast<std::ptrdiff_t>(n_faces));
  if (thorough) {
    // Axes perpendicular to two hull edges, from the longest edges.
    std::vector<std::pair<double, Vec3>> edges;
    for (const auto& t : hull.faces)
      for (int i = 0; i < 3; ++i) {
        const index_t a = t[i], b = t[(i + 1) % 3];
        if (a < b) {
          const Vec3 e = pts[b] - pts[a];
          edges.emplace_back(detail::norm(e), e);
        }
      }
    std::size_t keep = std::min<std::size_t>(48, edges.size());
    while (keep > 8 && keep * (keep - 1) / 2 > budget) --keep;
    std::partial_sort(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(keep), edges.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < keep; ++i)
      for (std::size_t j = i + 1; j < keep; ++j) {
        const Vec3 n = cross(edges[i].second, edges[j].second);
        const double len = detail::norm(n);
        if (len > 1e-9 * edges[i].first * edges[j].first) axes.push_back((1.0 / len) * n);
      }
  }
  std::vector<BoxCandidate> found(axes.size());
  detail::parallel_for(static_cast<index_t>(axes.size()),
                       detail::worker_count(static_cast<index_t>(axes.size()) * static_cast<index_t>(pts.size()), 1 << 16),
                       [&](int, index_t begin, index_t end) {
                         for (index_t i = begin; i < end; ++i) found[i] = best_about(pts, axes[i]);
                       });
  candidates.insert(candidates.end(), found.begin(), found.end());
  std::sort(candidates.begin(), candidates.end(),
            [](const BoxCandidate& a, const BoxCandidate& b) { return a.volume < b.volume; });
  const std::size_t starts =
      std::min<std::size_t>(thorough && pts.size() <= 20000 ? 8 : 2, candidates.size());
  std::vector<BoxCandidate> refined(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(starts));
  detail::parallel_for(static_cast<index_t>(starts), detail::worker_count(static_cast<index_t>(starts), 1),
                       [&](int, index_t begin, index_t end) {
                         for (index_t i = begin; i < end; ++i) refined[i] = refine(pts, refined[i]);
                       });
  const BoxCandidate best = *std::min_element(
      refined.begin(), refined.end(),
      [](const BoxCandidate& a, const BoxCandidate& b) { return a.volume < b.volume; });
  return make_box(pts, best.axes);
}

}  // namespace shapequery
