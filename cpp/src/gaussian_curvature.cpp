#include "shapequery/gaussian_curvature.hpp"

#include <limits>
#include <vector>

#include "detail/geometry.hpp"
#include "detail/mesh_queries.hpp"
#include "shapequery/error.hpp"
#include "detail/checks.hpp"

namespace shapequery {

namespace detail {

std::vector<double> vertex_areas_of_valid_mesh(const MeshView& mesh, VertexArea area) {
  std::vector<double> result(static_cast<std::size_t>(mesh.n_vertices), 0.0);
  if (area == VertexArea::voronoi && !mesh.is_triangle_mesh()) {
    for (index_t f = 0; f < mesh.n_faces; ++f)
      if (mesh.face_size(f) != 3)
        throw NotSupported("area='voronoi' (mixed Voronoi) is defined for triangles only, and "
                           "faces[" + std::to_string(f) + "] has " +
                           std::to_string(mesh.face_size(f)) +
                           " vertices: use area='barycentric' or triangulate");
  }
  parallel_scatter(mesh.n_faces, result, [&](index_t begin, index_t end, double* acc) {
    visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      prefetch_face_rows(mesh, f + prefetch_distance, acc, 1);
      const index_t k = size;
      if (area == VertexArea::barycentric) {
        const double share =
            0.5 * norm(newell_vector(mesh.vertices, face, size)) / static_cast<double>(k);
        for (index_t i = 0; i < k; ++i) acc[face[i]] += share;
        return;
      }
      // Mixed Voronoi areas (Meyer, Desbrun, Schroeder, Barr 2003): the Voronoi
      // region of each corner in a non-obtuse triangle, else half or a quarter of it.
      const Vec3 p[3] = {position(mesh.vertices, face[0]), position(mesh.vertices, face[1]),
                         position(mesh.vertices, face[2])};
      const double twice_area = norm(cross(p[1] - p[0], p[2] - p[0]));
      if (twice_area == 0) return;
      double d[3];  // dot products of the two edges at each corner
      for (int i = 0; i < 3; ++i) d[i] = dot(p[(i + 1) % 3] - p[i], p[(i + 2) % 3] - p[i]);
      const int obtuse = d[0] < 0 ? 0 : d[1] < 0 ? 1 : d[2] < 0 ? 2 : -1;
      for (int i = 0; i < 3; ++i) {
        if (obtuse >= 0) {
          acc[face[i]] += (i == obtuse ? 0.25 : 0.125) * twice_area;
          continue;
        }
        const int j = (i + 1) % 3, l = (i + 2) % 3;
        // (|p_i p_l|^2 cot(angle j) + |p_i p_j|^2 cot(angle l)) / 8, cot = dot / |cross|.
        const Vec3 eil = p[l] - p[i], eij = p[j] - p[i];
        acc[face[i]] += (dot(eil, eil) * d[j] + dot(eij, eij) * d[l]) / (8 * twice_area);
      }
    });
  });
  return result;
}

}  // namespace detail

std::vector<double> vertex_areas(const MeshView& mesh, VertexArea area) {
  if (area != VertexArea::barycentric && area != VertexArea::voronoi)
    throw InvalidInput("area: unknown VertexArea value");
  detail::check_mesh_layout(mesh);
  return detail::vertex_areas_of_valid_mesh(mesh, area);
}

std::vector<double> gaussian_curvature(const MeshView& mesh,
                                       const GaussianCurvatureOptions& options) {
  if (options.area != VertexArea::barycentric && options.area != VertexArea::voronoi)
    throw InvalidInput("area: unknown VertexArea value");
  if (options.boundary != BoundaryRule::gauss_bonnet && options.boundary != BoundaryRule::ignore)
    throw InvalidInput("boundary: unknown BoundaryRule value");
  detail::check_mesh_layout(mesh);
  const std::vector<double> areas = detail::vertex_areas_of_valid_mesh(mesh, options.area);
  std::vector<double> curvature = detail::angle_deficits_of_valid_mesh(mesh, options.boundary);
  for (std::size_t v = 0; v < curvature.size(); ++v)
    curvature[v] = areas[v] > 0 ? curvature[v] / areas[v]
                                : std::numeric_limits<double>::quiet_NaN();
  return curvature;
}

}  // namespace shapequery
