#include "shapequery/angle_deficits.hpp"

#include <vector>

#include "detail/geometry.hpp"
#include "detail/mesh_queries.hpp"
#include "detail/vertex_links.hpp"
#include "shapequery/error.hpp"
#include "detail/checks.hpp"

namespace shapequery {

namespace detail {

std::vector<double> angle_deficits_of_valid_mesh(const MeshView& mesh, BoundaryRule boundary) {
  const auto n = static_cast<std::size_t>(mesh.n_vertices);
  // With the Gauss-Bonnet rule each corner gives its vertex pi - angle and each
  // edge end takes pi/2 * (2 - faces of the edge); summed per vertex that is
  // pi * (corners - distinct edges) - angles, so only edge counts are needed.
  const double per_corner = boundary == BoundaryRule::gauss_bonnet ? pi : 0.0;
  std::vector<double> sums(2 * n, 0.0);  // per vertex: the corner terms, the corner count
  parallel_scatter(mesh.n_faces, sums, [&](index_t begin, index_t end, double* acc) {
    std::vector<double> polygon_angles;
    visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      prefetch_face_rows(mesh, f + prefetch_distance, acc, 2);
      const index_t k = size;
      double local[3];
      double* theta = local;
      if constexpr (!is_triangle_size<decltype(size)>) {
        if (polygon_angles.size() < static_cast<std::size_t>(k)) polygon_angles.resize(k);
        theta = polygon_angles.data();
      }
      newell_and_angles(mesh.vertices, face, size, theta);
      for (index_t i = 0; i < k; ++i) {
        double* out = acc + 2 * face[i];
        out[0] += per_corner - theta[i];
        out[1] += 1;
      }
    });
  });
  std::vector<double> deficit(n);
  for (std::size_t v = 0; v < n; ++v) deficit[v] = sums[2 * v] + (sums[2 * v + 1] > 0 ? 2 * pi : 0);
  if (boundary == BoundaryRule::gauss_bonnet) {
    const std::vector<index_t> degree = vertex_links(mesh).degree;
    for (std::size_t v = 0; v < n; ++v) deficit[v] -= pi * static_cast<double>(degree[v]);
  }
  return deficit;
}

}  // namespace detail

std::vector<double> angle_deficits(const MeshView& mesh, const AngleDeficitsOptions& options) {
  if (options.boundary != BoundaryRule::gauss_bonnet && options.boundary != BoundaryRule::ignore)
    throw InvalidInput("boundary: unknown BoundaryRule value");
  detail::check_mesh_layout(mesh);
  return detail::angle_deficits_of_valid_mesh(mesh, options.boundary);
}

}  // namespace shapequery
