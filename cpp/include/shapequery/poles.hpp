// Poles of a surface sample (Amenta & Bern; Amenta & Kolluri, section 3): for
// every sample, the two Voronoi vertices of its cell farthest from it on either
// side of the surface, and their polar balls.
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// The poles of n samples. A Voronoi vertex can be a pole of several samples:
/// each is stored once (one per Delaunay cell), and samples index into them.
struct Poles {
  index_t n_samples = 0;
  /// m pole centres (Voronoi vertices = Delaunay circumcentres).
  Matrix<double, 3> centers;
  /// m polar radii: distance from the centre to the samples of its cell.
  std::vector<double> radii;
  /// The first and second pole of each of the n samples, indices into `centers`.
  Matrix<index_t, 2> sample_poles;
  /// m flags: 1 when the pole's Delaunay cell has a vertex of the enclosing
  /// box, i.e. it stands in for a pole at infinity of a convex-hull sample.
  std::vector<std::uint8_t> from_box;

  index_t n_poles() const { return static_cast<index_t>(radii.size()); }
};

/// Non-owning view of poles (what the queries built on them read).
struct PolesView {
  const double* centers = nullptr;        ///< m x 3
  const double* radii = nullptr;          ///< m
  const index_t* sample_poles = nullptr;  ///< n x 2
  const std::uint8_t* from_box = nullptr; ///< m, may be null (no box poles)
  index_t n_samples = 0;
  index_t n_poles = 0;
};

inline PolesView view(const Poles& p) {
  return PolesView{p.centers.data.data(), p.radii.data(), p.sample_poles.data.data(),
                   p.from_box.data(), p.n_samples, p.n_poles()};
}


struct PolesOptions {
  /// Worker threads, as DelaunayOptions::threads: 0 = one per core (honours
  /// SHAPEQUERY_NUM_THREADS; sequential insertion below 100000 samples),
  /// 1 = sequential, k = CGAL's parallel (TBB) insertion with k threads.
  int threads = 0;
  /// Half-side of the enclosing cube, in units of the diagonal of the
  /// samples' bounding box (the cube is centred on that box). Its 8 corners
  /// join the triangulation so that every sample's Voronoi cell is bounded;
  /// the poles of cells with a corner stand in for poles at infinity.
  /// Precondition: >= 1.
  double box_scale = 2.0;
};

/// The poles of a surface sample by the Amenta-Bern rule (Amenta & Kolluri,
/// section 3): the 3-D Delaunay triangulation of the samples plus the 8
/// corners of an enclosing cube (see PolesOptions::box_scale), then one pass
/// over its cells computing every circumcentre once and one more reading them.
/// First pole of s: the farthest vertex of its Voronoi cell; second pole: the
/// farthest Voronoi vertex v of its cell with (v - s).(p1 - s) < 0.
/// Only Voronoi vertices that are a pole of some sample are stored.
/// @throws InvalidInput for fewer than 5 samples, a non-finite coordinate, an
///         exact duplicate (naming both indices), or box_scale < 1
/// @throws DegenerateInput when the samples do not span space (names the rank)
SHAPEQUERY_EXPORT Poles poles(const PointsView& samples, const PolesOptions& options = {});

}  // namespace shapequery
