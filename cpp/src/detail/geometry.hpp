// Polygon geometry defined once for every query: the Newell vector of a face and
// the interior angles at its corners. Private to the library.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "detail/atan2_batch.hpp"
#include "detail/checks.hpp"
#include "detail/parallel.hpp"

#include "shapequery/types.hpp"

namespace shapequery::detail {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
};
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 position(const double* vertices, index_t v) {
  const double* p = vertices + 3 * v;
  return {p[0], p[1], p[2]};
}
/// a / |a|, or zero when |a| is zero (zero-area faces contribute nothing).
inline Vec3 normalized_or_zero(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{};
}

constexpr double pi = 3.14159265358979323846;

/// Face size known at compile time (triangle meshes) or at run time (polygons).
using TriangleSize = std::integral_constant<index_t, 3>;
template <class K>
constexpr bool is_triangle_size = std::is_same_v<std::decay_t<K>, TriangleSize>;

/// Calls fn(face, corner_begin, indices_of_face, size) for faces [begin, end),
/// with `size` a compile-time 3 on triangle meshes so kernels unroll. Checks
/// every vertex index on the way (throwing InvalidInput for the first bad
/// face), so queries need only check_mesh_layout up front, and fetches the
/// vertices of faces a few steps ahead (see prefetch_face_rows).
///
/// visit_faces_fetching is the same with the rows fetched ahead named: `width`
/// values a vertex from `rows`, or none (nullptr) for a pass that reads the
/// indices alone. Fetching rows a pass never reads costs it DRAM bandwidth.
template <class T, class Fn>
void visit_faces_fetching(const MeshView& mesh, index_t begin, index_t end, const T* rows,
                          int width, Fn&& fn) {
  const auto n = static_cast<std::uint64_t>(mesh.n_vertices);
  if (mesh.is_triangle_mesh()) {
    for (index_t f = begin; f < end; ++f) {
      if (rows) prefetch_face_rows(mesh, f + prefetch_distance, rows, width);
      const index_t* face = mesh.indices + 3 * f;
      if ((static_cast<std::uint64_t>(face[0]) >= n) | (static_cast<std::uint64_t>(face[1]) >= n) |
          (static_cast<std::uint64_t>(face[2]) >= n))
        fail_face_index(mesh, f);
      fn(f, 3 * f, face, TriangleSize{});
    }
  } else {
    for (index_t f = begin; f < end; ++f) {
      if (rows) prefetch_face_rows(mesh, f + prefetch_distance, rows, width);
      const index_t first = mesh.offsets[f];
      const index_t k = mesh.offsets[f + 1] - first;
      const index_t* face = mesh.indices + first;
      bool bad = false;
      for (index_t i = 0; i < k; ++i) bad |= static_cast<std::uint64_t>(face[i]) >= n;
      if (bad) fail_face_index(mesh, f);
      fn(f, first, face, k);
    }
  }
}

template <class Fn>
void visit_faces(const MeshView& mesh, index_t begin, index_t end, Fn&& fn) {
  visit_faces_fetching(mesh, begin, end, mesh.vertices, 3, std::forward<Fn>(fn));
}

/// visit_faces for a pass that reads the indices alone: nothing fetched ahead.
template <class Fn>
void visit_face_indices(const MeshView& mesh, index_t begin, index_t end, Fn&& fn) {
  visit_faces_fetching(mesh, begin, end, static_cast<const double*>(nullptr), 0,
                       std::forward<Fn>(fn));
}

template <class Fn>
void visit_faces(const MeshView& mesh, Fn&& fn) {
  visit_faces(mesh, 0, mesh.n_faces, std::forward<Fn>(fn));
}

/// Newell vector sum_i (v_i - v_0) x (v_{i+1} - v_0): twice the vector area.
/// Exact for planar polygons, convex or not; for non-planar ones its length is
/// twice the area projected on the plane it is normal to. Relative to v_0 so a
/// mesh far from the origin keeps its precision.
template <class K>
Vec3 newell_vector(const double* vertices, const index_t* face, K size) {
  const Vec3 p0 = position(vertices, face[0]);
  if constexpr (is_triangle_size<K>) {
    return cross(position(vertices, face[1]) - p0, position(vertices, face[2]) - p0);
  } else {
    Vec3 n;
    Vec3 a = position(vertices, face[1]) - p0;
    for (index_t i = 2; i < size; ++i) {
      const Vec3 b = position(vertices, face[i]) - p0;
      n += cross(a, b);
      a = b;
    }
    return n;
  }
}

/// Interior angle at every corner of a face, written to angles[0..size).
///
/// The angle between the edges to the next and previous corners is
/// atan2(|a x b|, a . b) (accurate at every size, unlike arccos). In a polygon
/// of more than three corners a corner whose turn opposes the face's Newell
/// vector is reflex and gets 2*pi minus that angle, so a planar polygon's
/// angles are its true interior angles and sum to (size - 2) * pi. A corner
/// with a zero-length edge has no angle of its own: such corners share equally
/// what the others leave of (size - 2) * pi (a face (p, p, q) gets pi/2, pi/2,
/// 0, the limit of a vanishing edge), so every face still sums to (size - 2) * pi.
template <class K>
void corner_angles(const double* vertices, const index_t* face, K size, const Vec3& newell,
                   double* angles) {
  const index_t k = size;
  int undefined = 0;
  double defined_sum = 0;
  Vec3 prev = position(vertices, face[k - 1]);
  Vec3 here = position(vertices, face[0]);
  for (index_t i = 0; i < k; ++i) {
    const Vec3 next = position(vertices, face[i + 1 < k ? i + 1 : 0]);
    const Vec3 a = next - here;
    const Vec3 b = prev - here;
    const Vec3 c = cross(a, b);
    const double aa = dot(a, a), bb = dot(b, b);
    if (aa == 0 || bb == 0) {
      angles[i] = -1;  // marked, shared out below
      ++undefined;
    } else {
      double theta = std::atan2(norm(c), dot(a, b));
      if constexpr (!is_triangle_size<K>) {
        if (k > 3 && dot(c, newell) < 0) theta = 2 * pi - theta;
      }
      angles[i] = theta;
      defined_sum += theta;
    }
    prev = here;
    here = next;
  }
  if (undefined) {
    const double rest = static_cast<double>(k - 2) * pi - defined_sum;
    const double share = rest > 0 ? rest / undefined : 0.0;
    for (index_t i = 0; i < k; ++i)
      if (angles[i] < 0) angles[i] = share;
  }
}

/// The Newell vector of a face and its interior angles in one go (the polygon
/// path of visit_faces_with_angles).
template <class K>
Vec3 newell_and_angles(const double* vertices, const index_t* face, K size, double* angles) {
  const Vec3 n = newell_vector(vertices, face, size);
  corner_angles(vertices, face, size, n, angles);
  return n;
}

/// Calls fn(face, corner_begin, indices_of_face, size, newell, angles) for faces
/// [begin, end): the face's Newell vector and its interior angles (see
/// corner_angles), computed once for every query that weighs corners by angle.
///
/// Triangles go in blocks. A triangle's corners share one cross product (its
/// Newell vector), and the angle opposite the longest edge, the largest, is pi
/// minus the other two (small angles are computed directly, so nothing is lost
/// where it matters): one square root and two atan2 per triangle. The atan2
/// calls of a block run in a loop of their own, apart from the gathers and the
/// caller's scatter, vectorised (atan2_batch), so the memory accesses of
/// neighbouring faces overlap instead of waiting behind the library calls.
template <class Fn>
void visit_faces_with_angles(const MeshView& mesh, index_t begin, index_t end, Fn&& fn) {
  if (!mesh.is_triangle_mesh()) {
    std::vector<double> angles;
    visit_faces(mesh, begin, end, [&](index_t f, index_t first, const index_t* face, index_t k) {
      if (angles.size() < static_cast<std::size_t>(k)) angles.resize(static_cast<std::size_t>(k));
      const Vec3 n = newell_and_angles(mesh.vertices, face, k, angles.data());
      fn(f, first, face, k, n, angles.data());
    });
    return;
  }
  constexpr int block = 64;
  Vec3 newell[block];
  double y[2 * block], x[2 * block], atan[2 * block], angles[3 * block];
  signed char derived[block];  // the corner whose angle is pi minus the others; -1: all known
  for (index_t f0 = begin; f0 < end; f0 += block) {
    const int count = static_cast<int>(std::min<index_t>(block, end - f0));
    // visit_faces instantiates both face kinds; only triangles reach this one.
    visit_faces(mesh, f0, f0 + count, [&](index_t f, index_t, const index_t* face, auto size) {
      if constexpr (is_triangle_size<decltype(size)>) {
      const int j = static_cast<int>(f - f0);
      const Vec3 p0 = position(mesh.vertices, face[0]), p1 = position(mesh.vertices, face[1]),
                 p2 = position(mesh.vertices, face[2]);
      const Vec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
      const Vec3 c = cross(e0, p2 - p0);
      newell[j] = c;
      const double l0 = dot(e0, e0), l1 = dot(e1, e1), l2 = dot(e2, e2);
      if (l0 == 0 || l1 == 0 || l2 == 0) {  // coincident corners: corner_angles' convention
        corner_angles(mesh.vertices, face, TriangleSize{}, c, angles + 3 * j);
        derived[j] = -1;
        y[2 * j] = y[2 * j + 1] = 0;
        x[2 * j] = x[2 * j + 1] = 1;
        return;
      }
      const double s = norm(c);
      const double d[3] = {-dot(e0, e2), -dot(e1, e0), -dot(e2, e1)};
      // corner i is opposite edge e_{i+1}
      const int big = (l1 >= l0 && l1 >= l2) ? 0 : (l2 >= l0 ? 1 : 2);
      const int a = big == 0 ? 1 : 0, b = big == 2 ? 1 : 2;
      derived[j] = static_cast<signed char>(big);
      y[2 * j] = y[2 * j + 1] = s;
      x[2 * j] = d[a];
      x[2 * j + 1] = d[b];
      }
    });
    atan2_batch(y, x, atan, 2 * count);
    for (int j = 0; j < count; ++j) {
      double* theta = angles + 3 * j;
      const int big = derived[j];
      if (big >= 0) {
        const int a = big == 0 ? 1 : 0, b = big == 2 ? 1 : 2;
        theta[a] = atan[2 * j];
        theta[b] = atan[2 * j + 1];
        theta[big] = pi - theta[a] - theta[b];
      }
      const index_t f = f0 + j;
      fn(f, 3 * f, mesh.indices + 3 * f, TriangleSize{}, newell[j], theta);
    }
  }
}

}  // namespace shapequery::detail
