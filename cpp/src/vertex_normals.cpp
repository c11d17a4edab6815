#include "shapequery/vertex_normals.hpp"

#include <vector>

#include "detail/geometry.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {
namespace {

using detail::Vec3;

// Adds weight(face) * its unit normal to each corner's vertex, then normalises.
template <NormalWeighting W>
void accumulate(const MeshView& mesh, Matrix<double, 3>& normals) {
  std::vector<double> angles;
  double* acc = normals.data.data();
  detail::visit_faces(mesh, [&](index_t, index_t, const index_t* face, auto size) {
    const index_t k = size;
    const Vec3 newell = detail::newell_vector(mesh.vertices, face, size);
    if constexpr (W == NormalWeighting::area || W == NormalWeighting::area_per_vertex) {
      // The Newell vector is already normal * (2 * area): no square root needed.
      const Vec3 n = W == NormalWeighting::area ? newell : (1.0 / static_cast<double>(k)) * newell;
      for (index_t i = 0; i < k; ++i) {
        double* out = acc + 3 * face[i];
        out[0] += n.x;
        out[1] += n.y;
        out[2] += n.z;
      }
    } else {
      const Vec3 n = detail::normalized_or_zero(newell);
      if constexpr (W == NormalWeighting::uniform) {
        for (index_t i = 0; i < k; ++i) {
          double* out = acc + 3 * face[i];
          out[0] += n.x;
          out[1] += n.y;
          out[2] += n.z;
        }
      } else {
        double local[3];
        double* theta = local;
        if constexpr (!detail::is_triangle_size<decltype(size)>) {
          if (angles.size() < static_cast<std::size_t>(k)) angles.resize(k);
          theta = angles.data();
        }
        detail::corner_angles(mesh.vertices, face, size, newell, theta);
        for (index_t i = 0; i < k; ++i) {
          double* out = acc + 3 * face[i];
          out[0] += theta[i] * n.x;
          out[1] += theta[i] * n.y;
          out[2] += theta[i] * n.z;
        }
      }
    }
  });
  for (index_t v = 0; v < normals.rows; ++v) {
    double* out = normals.row(v);
    const Vec3 n = detail::normalized_or_zero({out[0], out[1], out[2]});
    out[0] = n.x;
    out[1] = n.y;
    out[2] = n.z;
  }
}

}  // namespace

Matrix<double, 3> vertex_normals(const MeshView& mesh, const VertexNormalsOptions& options) {
  check_mesh(mesh);
  Matrix<double, 3> normals(mesh.n_vertices);
  switch (options.weighting) {
    case NormalWeighting::uniform: accumulate<NormalWeighting::uniform>(mesh, normals); break;
    case NormalWeighting::area: accumulate<NormalWeighting::area>(mesh, normals); break;
    case NormalWeighting::area_per_vertex:
      accumulate<NormalWeighting::area_per_vertex>(mesh, normals);
      break;
    case NormalWeighting::angle: accumulate<NormalWeighting::angle>(mesh, normals); break;
    default: throw InvalidInput("weighting: unknown NormalWeighting value");
  }
  return normals;
}

}  // namespace shapequery
