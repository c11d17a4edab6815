// The power crust (Amenta, Choi & Kolluri 2001): the poles of a surface sample
// labeled inner / outer by propagation over their power diagram, the surface
// that separates inner from outer power cells, and the power shape (the
// regular triangulation of the poles restricted to the inner ones).
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/points.hpp"
#include "shapequery/poles.hpp"
#include "shapequery/simplicial_complex.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

struct PowerCrustOptions {
  /// Worker threads for the regular triangulation of the poles, as
  /// DelaunayOptions::threads (0 = one per core, 1 = sequential).
  int threads = 0;
  /// Neighbouring poles get the same label only when their balls meet at an
  /// angle whose cosine, (r1^2 + r2^2 - d^2) / (2 r1 r2), exceeds this
  /// (0: the balls meet at more than a right angle; precondition in [-1, 1)).
  double deep_intersection = 0.0;
  /// Poles whose centre lies outside the samples' bounding box enlarged by
  /// this fraction of its diagonal on every side start outer (with the box
  /// poles). Precondition: >= 0.
  double box_margin = 0.05;
  /// False: labels and confidence only (no crust, no power shape).
  bool crust = true;
  /// Merge crust vertices that coincide (joined by a crust edge no longer than
  /// kCrustMergeTolerance of the samples' bounding-box diagonal) and drop the
  /// faces left with fewer than three vertices. The poles' balls through one
  /// sample meet there in a power vertex of high degree, which the regular
  /// triangulation splits into many cells with (up to rounding) the same
  /// power vertex: without the merge the crust has near-zero-area faces and
  /// several vertices at such a sample. The crust stays closed and oriented
  /// with the same genus and (up to the tolerance) the same area. False: every
  /// cell's power vertex and every inner-outer face, as the triangulation
  /// gives them.
  bool merge_degenerate = true;
};

/// Crust vertices joined by an edge no longer than this fraction of the
/// samples' bounding-box diagonal are one vertex (PowerCrustOptions::
/// merge_degenerate): above the rounding of the coincident power vertices
/// (1e-17 to 1e-9 of the diagonal on 2e4 torus samples, the tail from nearly
/// flat cells), and below all but about one in 10^5 true crust edges, whose
/// merge moves a vertex by no more than this.
inline constexpr double kCrustMergeTolerance = 1e-8;

/// The labels, the crust and the power shape; pole indices are the caller's.
struct PowerCrust {
  /// m labels: +1 inner, -1 outer, 0 unlabeled (also for entries of `poles`
  /// that are no sample's pole).
  std::vector<std::int8_t> labels;
  /// m values in [0, 1]: |in - out| of the propagation when the pole was
  /// labeled (1 for the box poles and poles outside the enlarged box), 0 for
  /// unlabeled poles.
  std::vector<double> confidence;
  index_t n_unlabeled = 0;
  /// The crust: its power vertices (weighted circumcentres of the regular
  /// triangulation of the poles, each once; coincident ones merged with
  /// merge_degenerate) and its polygons in CSR form (face_offsets: f + 1),
  /// counter-clockwise seen from the outer side.
  Matrix<double, 3> vertices;
  std::vector<index_t> face_offsets{0};
  std::vector<index_t> face_indices;
  /// Per face: the inner and the outer pole it separates (with
  /// merge_degenerate, a face pinched at a merged vertex is split into loops
  /// that share the row).
  Matrix<index_t, 2> face_poles;
  /// Inner-outer faces left out because they are unbounded (the crust has a
  /// hole there); 0 for a well-sampled closed surface.
  index_t n_open_faces = 0;
  /// The regular triangulation of the poles restricted to the inner poles:
  /// every simplex whose vertices are all inner (indices into the poles).
  SimplicialComplex power_shape;
};

/// Labels the poles of `samples` and builds the power crust and power shape
/// from ONE regular triangulation of the poles (weights = squared radii);
/// only poles that are some sample's pole take part. Labeling (the power
/// crust's priority-queue propagation): box poles and poles outside the
/// enlarged bounding box start outer with confidence 1; labeling a pole with
/// confidence c passes c * w to unlabeled neighbours, on the same side over
/// regular-triangulation edges whose balls intersect deeply (w = the cosine
/// above), on the other side to the other pole of each of its samples (w = -cos
/// of the angle between the two poles seen from the sample); the pole whose
/// in/out evidence is the most one-sided is labeled next. Every pole is taken
/// from the queue at most once (no recursion; O(E log E) for E edges).
/// Hidden poles (no power cell) still get labels through their samples.
/// @throws InvalidInput for bad samples, poles (shapes, indices, non-finite
///         values, negative radii) or options
/// @throws DegenerateInput when the poles do not span space
SHAPEQUERY_EXPORT PowerCrust power_crust(const PointsView& samples, const PolesView& poles,
                                         const PowerCrustOptions& options = {});

/// Fixed labels, one per pole (+1 inner, -1 outer, 0 unlabeled).
using LabelsView = VectorView<std::int8_t>;

/// The power crust with the poles' labels given (e.g. from a closed mesh or
/// oriented normals) instead of propagated: the confidence is |label|;
/// deep_intersection and box_margin are not used.
/// @throws InvalidInput as above, or for labels of another length or outside {-1, 0, 1}
SHAPEQUERY_EXPORT PowerCrust power_crust(const PointsView& samples, const PolesView& poles,
                                         const LabelsView& labels,
                                         const PowerCrustOptions& options = {});

}  // namespace shapequery
