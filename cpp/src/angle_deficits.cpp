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
  const index_t n = mesh.n_vertices;
  const bool gauss_bonnet = boundary == BoundaryRule::gauss_bonnet;
  // Each edge end at v takes pi/2 * (2 - faces of the edge); summed over the
  // edges at v that is pi * (distinct edges - corners), so for the Gauss-Bonnet
  // rule the vertex links' edge counts suffice. On triangle meshes the links'
  // per-vertex pass sums the angles as well, and no face sweep is needed.
  VertexLinks links;
  if (gauss_bonnet) links = vertex_links(mesh, {false, false, /*triangle_angles=*/true});
  const auto deficit_of = [&](index_t v, double angle_sum, bool in_a_face) {
    if (!in_a_face) return 0.0;
    const double boundary_term =
        gauss_bonnet ? pi * static_cast<double>(links.degree[v] - links.corners[v]) : 0.0;
    return 2 * pi - angle_sum - boundary_term;
  };
  if (gauss_bonnet && mesh.is_triangle_mesh()) {
    std::vector<double> deficit(static_cast<std::size_t>(n));
    parallel_for(n, worker_count(n), [&](int, index_t begin, index_t end) {
      for (index_t v = begin; v < end; ++v)
        deficit[v] = deficit_of(v, links.angle_sums[v], links.corners[v] > 0);
    });
    return deficit;
  }
  // Scatter the angles over the faces: per vertex the angle sum and, unless
  // the links give it, the corner count.
  const int width = gauss_bonnet ? 1 : 2;
  std::vector<double> deficit(static_cast<std::size_t>(width * n), 0.0);
  parallel_scatter(
      mesh.n_faces, deficit, width,
      [&](index_t begin, index_t end, double* acc) {
        visit_faces_with_angles(mesh, begin, end,
                                [&](index_t f, index_t, const index_t* face, auto size,
                                    const Vec3&, const double* theta) {
                                  prefetch_face_rows(mesh, f + prefetch_distance, acc, width);
                                  const index_t k = size;
                                  for (index_t i = 0; i < k; ++i) {
                                    double* out = acc + width * face[i];
                                    out[0] += theta[i];
                                    if (width == 2) out[1] += 1;
                                  }
                                });
      },
      [&](index_t begin, index_t end) {
        for (index_t v = begin; v < end; ++v) {
          double* d = deficit.data() + width * v;
          d[0] = deficit_of(v, d[0], width == 1 ? links.corners[v] > 0 : d[1] > 0);
        }
      });
  if (width == 2) {  // compact the (deficit, count) rows in place
    for (index_t v = 0; v < n; ++v) deficit[v] = deficit[2 * v];
    deficit.resize(static_cast<std::size_t>(n));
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
