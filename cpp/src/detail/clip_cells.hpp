// The cells of a power (or Voronoi) diagram clipped to the bounds (a box cut
// by half-spaces): each cell is the bounds cut by its neighbours' half-spaces,
// or its own ridges when the whole cell lies inside. No CGAL here.
#pragma once

#include "detail/vertex_star.hpp"
#include "shapequery/voronoi.hpp"

namespace shapequery::detail {

/// Fills out.cells with the clipped cells of the diagram dual to `t` (a
/// triangulation of `points`, weighted by `weights` or unweighted when null,
/// with incidence `inc`); out.vertices and out.cell_unbounded must be set.
void clip_cells(const Triangulation& t, const Incidence& inc, const PointsView& points,
                const double* weights, const VoronoiOptions& options, PowerDiagram& out);

}  // namespace shapequery::detail
