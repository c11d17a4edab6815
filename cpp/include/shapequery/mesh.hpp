// Validation of mesh views, shared by every mesh query.
#pragma once

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Checks a mesh view against the MeshView contract and throws InvalidInput naming
/// the first offending element: non-finite vertex coordinates, negative counts,
/// offsets that do not start at 0 or decrease, faces with fewer than 3 vertices,
/// and vertex indices outside [0, n_vertices). Every query calls it first.
SHAPEQUERY_EXPORT void check_mesh(const MeshView& mesh);

}  // namespace shapequery
