// Angle deficits (discrete Gaussian curvature integrated over a vertex).
#pragma once

#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Which rule gives a boundary vertex its deficit.
enum class BoundaryRule {
  /// 2*pi minus the angle sum at interior vertices, pi minus it on a boundary.
  /// In general each edge at v that has c faces adds (c - 2) * pi/2 to v, so
  /// a simple boundary vertex loses pi and the sum over all vertices is exactly
  /// 2*pi*chi (V - E + F) for every mesh of planar faces, closed or not.
  gauss_bonnet,
  /// 2*pi minus the angle sum at every vertex, boundary or not (what trimesh and
  /// libigl compute); the sum equals 2*pi*chi only on closed meshes.
  ignore,
};

struct AngleDeficitsOptions {
  BoundaryRule boundary = BoundaryRule::gauss_bonnet;
};

/// Angle deficit of every vertex. Corner angles are interior angles (above pi
/// at reflex corners); a vertex in no face gets 0.
/// @return n_vertices values
/// @throws InvalidInput if the mesh breaks the MeshView contract
SHAPEQUERY_EXPORT std::vector<double> angle_deficits(const MeshView& mesh,
                                                     const AngleDeficitsOptions& options = {});

}  // namespace shapequery
