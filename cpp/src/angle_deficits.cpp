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
  // Each edge end at v takes pi/2 * (2 - faces of the edge); summed over the
  // edges at v that is pi * (distinct edges - corners), so for the Gauss-Bonnet
  // rule the vertex links' edge counts suffice. (Summing the angles in the
  // links' own face sweep was tried: its scattered 16-byte slots were slower.)
  VertexLinks links;
  if (boundary == BoundaryRule::gauss_bonnet) links = vertex_links(mesh);
  // Per vertex the angle sum and, unless the links give it, the corner count.
  const int width = boundary == BoundaryRule::gauss_bonnet ? 1 : 2;
  std::vector<double> deficit(width * n, 0.0);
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
          if (width == 1) {  // 2 pi - angles - pi * (edges - corners); 0 in no face
            const index_t corners = links.corners[v];
            d[0] = corners ? 2 * pi - d[0] - pi * static_cast<double>(links.degree[v] - corners)
                           : 0.0;
          } else {
            d[0] = d[1] > 0 ? 2 * pi - d[0] : 0.0;
          }
        }
      });
  if (width == 2) {  // compact the (deficit, count) rows in place
    for (std::size_t v = 0; v < n; ++v) deficit[v] = deficit[2 * v];
    deficit.resize(n);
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
