#include "shapequery/vertex_normals.hpp"

#include <vector>

#include "detail/geometry.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"
#include "detail/checks.hpp"

namespace shapequery {
namespace {

using detail::Vec3;

// Adds weight * unit normal of every face in [begin, end) to its vertices' rows of `acc`.
template <NormalWeighting W>
void accumulate(const MeshView& mesh, index_t begin, index_t end, double* acc) {
  const auto add = [&](index_t vertex, double s, const Vec3& n) {
    double* out = acc + 3 * vertex;
    out[0] += s * n.x;
    out[1] += s * n.y;
    out[2] += s * n.z;
  };
  if constexpr (W == NormalWeighting::angle) {
    detail::visit_faces_with_angles(
        mesh, begin, end,
        [&](index_t f, index_t, const index_t* face, auto size, const Vec3& newell,
            const double* theta) {
          detail::prefetch_face_rows(mesh, f + detail::prefetch_distance, acc, 3);
          const index_t k = size;
          const Vec3 n = detail::normalized_or_zero(newell);
          for (index_t i = 0; i < k; ++i) add(face[i], theta[i], n);
        });
  } else {
    detail::visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      detail::prefetch_face_rows(mesh, f + detail::prefetch_distance, acc, 3);
      const index_t k = size;
      const Vec3 newell = detail::newell_vector(mesh.vertices, face, size);
      // The Newell vector is normal * (2 * area): area weights need no square root.
      const Vec3 n = W == NormalWeighting::uniform ? detail::normalized_or_zero(newell) : newell;
      const double s = W == NormalWeighting::area_per_vertex ? 1.0 / static_cast<double>(k) : 1.0;
      for (index_t i = 0; i < k; ++i) add(face[i], s, n);
    });
  }
}

template <NormalWeighting W>
Matrix<double, 3> weighted_normals(const MeshView& mesh) {
  Matrix<double, 3> normals(mesh.n_vertices);
  detail::parallel_scatter(
      mesh.n_faces, normals.data, 3,
      [&](index_t begin, index_t end, double* acc) { accumulate<W>(mesh, begin, end, acc); },
      [&](index_t begin, index_t end) {
        for (index_t v = begin; v < end; ++v) {
          double* out = normals.row(v);
          const Vec3 n = detail::normalized_or_zero({out[0], out[1], out[2]});
          out[0] = n.x;
          out[1] = n.y;
          out[2] = n.z;
        }
      });
  return normals;
}

}  // namespace

Matrix<double, 3> vertex_normals(const MeshView& mesh, const VertexNormalsOptions& options) {
  detail::check_mesh_layout(mesh);
  switch (options.weighting) {
    case NormalWeighting::uniform: return weighted_normals<NormalWeighting::uniform>(mesh);
    case NormalWeighting::area: return weighted_normals<NormalWeighting::area>(mesh);
    case NormalWeighting::area_per_vertex:
      return weighted_normals<NormalWeighting::area_per_vertex>(mesh);
    case NormalWeighting::angle: return weighted_normals<NormalWeighting::angle>(mesh);
  }
  throw InvalidInput("weighting: unknown NormalWeighting value");
}

}  // namespace shapequery
