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
  std::vector<double> sums(2 * n, 0.0);  // per vertex: the angle sum, the corner count
  parallel_scatter(mesh.n_faces, sums, [&](index_t begin, index_t end, double* acc) {
    visit_faces_with_angles(mesh, begin, end,
                            [&](index_t f, index_t, const index_t* face, auto size, const Vec3&,
                                const double* theta) {
                              prefetch_face_rows(mesh, f + prefetch_distance, acc, 2);
                              const index_t k = size;
                              for (index_t i = 0; i < k; ++i) {
                                double* out = acc + 2 * face[i];
                                out[0] += theta[i];
                                out[1] += 1;
                              }
                            });
  });
  std::vector<double> deficit(n, 0.0);
  for (std::size_t v = 0; v < n; ++v)
    if (sums[2 * v + 1] > 0) deficit[v] = 2 * pi - sums[2 * v];
  if (boundary == BoundaryRule::gauss_bonnet) {
    // Each edge end at v takes pi/2 * (2 - faces of the edge); summed over the
    // edges at v that is pi * (distinct edges - corners): the edge counts of
    // the vertex links suffice. (Summing the angles in the links' own face
    // sweep was tried: its scattered 16-byte slots made it slower.)
    const std::vector<index_t> degree = vertex_links(mesh).degree;
    for (std::size_t v = 0; v < n; ++v)
      deficit[v] -= pi * (static_cast<double>(degree[v]) - sums[2 * v + 1]);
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
