// Mass properties of the solid a closed polygon mesh bounds: volume, centre of
// mass and inertia by Mirtich's method (divergence theorem, projection, Green).
#pragma once

#include <array>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// What the mesh must satisfy before its integrals are taken as a solid's.
enum class Closure {
  /// Every edge in exactly two faces, used once in each direction. Checked by
  /// the fingerprint of `cycle` and, when it is zero, a scan proving that no
  /// directed edge is used twice (the edges, bucketed by blocks of source
  /// vertices during the integration, each block grouped by source in
  /// cache); only a mesh that fails gets the exact edge count, which names
  /// its edges. Open, non-manifold and inconsistently oriented meshes throw
  /// NotClosed.
  manifold,
  /// Every directed edge (a, b) matched by a reverse one (b, a): the surface is
  /// a closed cycle, so the integrals are those of its winding-number field
  /// (the solid's where that is 0 or 1). Checked by a 64-bit fingerprint fused
  /// into the integration pass (an unmatched edge goes unnoticed with
  /// probability about 2^-64); balanced non-manifold edges (two cubes sharing
  /// an edge) pass. When the fingerprint fails, the exact count names the edges.
  cycle,
  /// No check: integrate anyway. The result's is_solid says whether the
  /// fingerprint found the surface closed.
  none,
};

struct MassPropertiesOptions {
  /// Mass per unit volume; finite and positive.
  double density = 1.0;
  Closure closure = Closure::manifold;
  /// Also integrate every vertex-connected component on its own.
  bool per_component = false;
};

/// Mass properties of one solid. The inertia tensor is about the centre of
/// mass, I = density * integral of (|r|^2 E - r r^T) dV, row-major: diagonal
/// entries are moments of inertia, off-diagonal entries are minus the products
/// of inertia (I_xy = -density * integral of x y dV).
struct MassProperties {
  double volume = 0;  ///< positive; the enclosed volume
  double mass = 0;    ///< density * volume
  double area = 0;    ///< surface area
  std::array<double, 3> center_of_mass{};
  std::array<double, 9> inertia{};  ///< about center_of_mass
  /// The area-weighted mean of the surface: integral of x dA / area.
  std::array<double, 3> surface_centroid{};
  /// The signed volume was negative (faces wound clockwise seen from outside):
  /// the values are those of the solid with the orientation flipped.
  bool inverted = false;
  /// The closure check passed (with Closure::none, the fingerprint's verdict).
  bool is_solid = true;
};

struct MassPropertiesResult {
  /// The union of all components, counted with their orientation: a component
  /// wound opposite to the whole (a cavity) is subtracted, overlapping ones add.
  MassProperties total;
  /// One record per vertex-connected component (numbered as topology's
  /// face_components), each by its own orientation; only with per_component.
  std::vector<MassProperties> components;
  /// Exact counts when they were made (Closure::manifold, or a failed
  /// fingerprint; 0 and 0 when Closure::manifold passed); -1 when not counted.
  index_t boundary_edges = -1;
  index_t non_manifold_edges = -1;
};

/// Volume, mass, area, centre of mass and inertia of the solid bounded by a
/// polygon mesh. Planar polygons are integrated directly (Mirtich 1996);
/// non-planar ones as the fan of triangles about their vertex centroid.
/// Integrals are taken about a vertex of the mesh, so meshes far from the
/// origin keep their relative accuracy.
/// @throws InvalidInput for a bad mesh or density; NotClosed when the closure
///         check fails; DegenerateInput for an empty mesh or one enclosing no volume
SHAPEQUERY_EXPORT MassPropertiesResult mass_properties(const MeshView& mesh,
                                                       const MassPropertiesOptions& options = {});

}  // namespace shapequery
