#include "shapequery/angle_deficits.hpp"

#include <vector>

#include "detail/edge_table.hpp"
#include "detail/geometry.hpp"
#include "detail/mesh_queries.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {

namespace detail {

std::vector<double> angle_deficits_of_valid_mesh(const MeshView& mesh, BoundaryRule boundary) {
  const auto n = static_cast<std::size_t>(mesh.n_vertices);
  std::vector<double> deficit(n, 0.0);
  std::vector<index_t> corners(n, 0);
  std::vector<double> angles;
  // With the Gauss-Bonnet rule each corner gives its vertex pi - angle and each
  // edge end takes pi/2 * (2 - faces of the edge); summed per vertex that is
  // pi * (corners - distinct edges) - angles, so only edge counts are needed.
  const double per_corner = boundary == BoundaryRule::gauss_bonnet ? pi : 0.0;
  visit_faces(mesh, [&](index_t, index_t, const index_t* face, auto size) {
    const index_t k = size;
    double local[3];
    double* theta = local;
    if constexpr (!is_triangle_size<decltype(size)>) {
      if (angles.size() < static_cast<std::size_t>(k)) angles.resize(k);
      theta = angles.data();
    }
    corner_angles(mesh.vertices, face, size, newell_vector(mesh.vertices, face, size), theta);
    for (index_t i = 0; i < k; ++i) {
      deficit[face[i]] += per_corner - theta[i];
      ++corners[face[i]];
    }
  });
  for (std::size_t v = 0; v < n; ++v)
    if (corners[v]) deficit[v] += 2 * pi;
  if (boundary == BoundaryRule::gauss_bonnet) {
    const EdgeTable table = build_edge_table(mesh);
    table.for_each_edge([&](index_t lower, index_t upper, const HalfEdge*, const HalfEdge*) {
      deficit[lower] -= pi;
      deficit[upper] -= pi;
    });
  }
  return deficit;
}

}  // namespace detail

std::vector<double> angle_deficits(const MeshView& mesh, const AngleDeficitsOptions& options) {
  if (options.boundary != BoundaryRule::gauss_bonnet && options.boundary != BoundaryRule::ignore)
    throw InvalidInput("boundary: unknown BoundaryRule value");
  check_mesh(mesh);
  return detail::angle_deficits_of_valid_mesh(mesh, options.boundary);
}

}  // namespace shapequery
