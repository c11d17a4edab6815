// Face normals and face areas of polygon meshes (Newell's method).
#pragma once

#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Unit normal of every face, from its Newell vector N = sum_i (v_i - v_0) x (v_{i+1} - v_0).
/// N is exact for planar polygons, convex or not, and gives non-planar polygons
/// the normal of their best projection plane. Faces of zero area get a zero row.
/// @param mesh  a valid mesh view (see check_mesh)
/// @return      n_faces x 3
/// @throws InvalidInput if the mesh breaks the MeshView contract
SHAPEQUERY_EXPORT Matrix<double, 3> face_normals(const MeshView& mesh);

/// Area of every face: half the length of its Newell vector (the projected area
/// for a non-planar polygon, the exact area for a planar one).
/// @return n_faces values
SHAPEQUERY_EXPORT std::vector<double> face_areas(const MeshView& mesh);

}  // namespace shapequery
