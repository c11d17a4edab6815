#include "shapequery/face_normals.hpp"

#include "detail/geometry.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {

Matrix<double, 3> face_normals(const MeshView& mesh) {
  check_mesh(mesh);
  Matrix<double, 3> normals(mesh.n_faces);
  detail::visit_faces(mesh, [&](index_t f, index_t, const index_t* face, auto size) {
    const detail::Vec3 n =
        detail::normalized_or_zero(detail::newell_vector(mesh.vertices, face, size));
    double* out = normals.row(f);
    out[0] = n.x;
    out[1] = n.y;
    out[2] = n.z;
  });
  return normals;
}

std::vector<double> face_areas(const MeshView& mesh) {
  check_mesh(mesh);
  std::vector<double> areas(static_cast<std::size_t>(mesh.n_faces));
  detail::visit_faces(mesh, [&](index_t f, index_t, const index_t* face, auto size) {
    areas[f] = 0.5 * detail::norm(detail::newell_vector(mesh.vertices, face, size));
  });
  return areas;
}

}  // namespace shapequery
