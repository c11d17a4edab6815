// Area-uniform random samples of a mesh surface.
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

struct SampleSurfaceOptions {
  /// Seed of the generator (mt19937_64): same mesh, count and seed, same samples,
  /// whatever the number of threads.
  std::uint64_t seed = 0;
};

/// Points drawn independently and uniformly by area on a mesh's surface.
struct SurfaceSamples {
  Matrix<double, 3> points;       ///< count x 3
  std::vector<index_t> face_index;  ///< count: the face each point lies on
};

/// Draws `count` points uniformly by area from the faces of `mesh`.
///
/// Triangles are sampled as they are; a polygon of k > 3 corners is the fan of
/// k triangles about its vertex centroid (the foundation's convention), which
/// is the polygon itself when it is star-shaped about that centroid (every
/// convex polygon). Faces of zero area are never chosen. The samples come in
/// blocks of 65536, block b drawn from mt19937_64 seeded with (seed, b), so the
/// result does not depend on the number of threads.
/// @param mesh   a valid mesh view (see check_mesh)
/// @param count  number of samples, >= 0
/// @throws InvalidInput for a negative count or a mesh breaking the MeshView contract
/// @throws DegenerateInput when count > 0 and the surface has zero area (or no faces)
SHAPEQUERY_EXPORT SurfaceSamples sample_surface(const MeshView& mesh, index_t count,
                                                const SampleSurfaceOptions& options = {});

}  // namespace shapequery
