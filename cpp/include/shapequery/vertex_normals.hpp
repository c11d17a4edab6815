// Vertex normals with the four weightings of the lecture "Querying your geometry".
#pragma once

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// How incident face normals are averaged at a vertex.
enum class NormalWeighting {
  uniform,          ///< method 1: mean of the unit normals of incident faces
  area,             ///< method 2: weighted by face area
  area_per_vertex,  ///< method 2a: weighted by face area / number of the face's vertices
  angle,            ///< method 3: weighted by the face's interior angle at the vertex
};

struct VertexNormalsOptions {
  NormalWeighting weighting = NormalWeighting::angle;
};

/// Unit normal of every vertex of a polygon mesh.
/// The interior angle of a reflex corner of a non-convex polygon is above pi.
/// @return n_vertices x 3; a zero row for a vertex in no face (or whose weighted
///         sum vanishes, e.g. one touched only by zero-area faces)
/// @throws InvalidInput if the mesh breaks the MeshView contract
SHAPEQUERY_EXPORT Matrix<double, 3> vertex_normals(const MeshView& mesh,
                                                   const VertexNormalsOptions& options = {});

}  // namespace shapequery
