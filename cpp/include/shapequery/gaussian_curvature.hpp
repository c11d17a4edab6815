// Pointwise discrete Gaussian curvature: angle deficit over a vertex area.
#pragma once

#include <vector>

#include "shapequery/angle_deficits.hpp"
#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// The area a vertex stands for.
enum class VertexArea {
  barycentric,  ///< each face gives area / (its vertex count) to each of its vertices
  voronoi,      ///< mixed Voronoi area (Meyer et al. 2003); triangle meshes only
};

struct GaussianCurvatureOptions {
  VertexArea area = VertexArea::voronoi;
  BoundaryRule boundary = BoundaryRule::gauss_bonnet;
};

/// Angle deficit divided by vertex area; NaN where the vertex area is zero
/// (a vertex in no face, or touched only by zero-area faces).
/// @throws InvalidInput if the mesh breaks the MeshView contract
/// @throws NotSupported for VertexArea::voronoi on a mesh with non-triangle faces
SHAPEQUERY_EXPORT std::vector<double> gaussian_curvature(
    const MeshView& mesh, const GaussianCurvatureOptions& options = {});

/// The vertex areas gaussian_curvature divides by (they sum to the total face area).
SHAPEQUERY_EXPORT std::vector<double> vertex_areas(const MeshView& mesh,
                                                   VertexArea area = VertexArea::voronoi);

}  // namespace shapequery
