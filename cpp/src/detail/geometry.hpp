// Polygon geometry defined once for every query: the Newell vector of a face and
// the interior angles at its corners. Private to the library.
#pragma once

#include <cmath>
#include <type_traits>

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

/// Calls fn(face, corner_begin, indices_of_face, size) for every face, with
/// `size` a compile-time 3 on triangle meshes so kernels unroll.
template <class Fn>
void visit_faces(const MeshView& mesh, Fn&& fn) {
  if (mesh.is_triangle_mesh()) {
    for (index_t f = 0; f < mesh.n_faces; ++f) fn(f, 3 * f, mesh.indices + 3 * f, TriangleSize{});
  } else {
    for (index_t f = 0; f < mesh.n_faces; ++f) {
      const index_t begin = mesh.offsets[f];
      fn(f, begin, mesh.indices + begin, mesh.offsets[f + 1] - begin);
    }
  }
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

}  // namespace shapequery::detail
