// Query kernels on meshes already checked by check_mesh, so that a query built
// from others (gaussian_curvature) validates its input once.
#pragma once

#include <vector>

#include "shapequery/angle_deficits.hpp"
#include "shapequery/gaussian_curvature.hpp"
#include "shapequery/types.hpp"

namespace shapequery::detail {

std::vector<double> angle_deficits_of_valid_mesh(const MeshView& mesh, BoundaryRule boundary);
std::vector<double> vertex_areas_of_valid_mesh(const MeshView& mesh, VertexArea area);

}  // namespace shapequery::detail
