#include "shapequery/face_normals.hpp"

#include "detail/geometry.hpp"
#include "detail/parallel.hpp"
#include "detail/checks.hpp"

namespace shapequery {

Matrix<double, 3> face_normals(const MeshView& mesh) {
  detail::check_mesh_layout(mesh);
  Matrix<double, 3> normals(mesh.n_faces);
  const auto face_range = [&](int, index_t begin, index_t end) {
    detail::visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      const detail::Vec3 n =
          detail::normalized_or_zero(detail::newell_vector(mesh.vertices, face, size));
      double* out = normals.row(f);
      out[0] = n.x;
      out[1] = n.y;
      out[2] = n.z;
    });
  };
  detail::parallel_for(mesh.n_faces, detail::worker_count(mesh.n_faces), face_range);
  return normals;
}

std::vector<double> face_areas(const MeshView& mesh) {
  detail::check_mesh_layout(mesh);
  std::vector<double> areas(static_cast<std::size_t>(mesh.n_faces));
  const auto face_range = [&](int, index_t begin, index_t end) {
    detail::visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      areas[f] = 0.5 * detail::norm(detail::newell_vector(mesh.vertices, face, size));
    });
  };
  detail::parallel_for(mesh.n_faces, detail::worker_count(mesh.n_faces), face_range);
  return areas;
}

}  // namespace shapequery
