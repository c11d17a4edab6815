// The undirected edges of a polygon mesh with the half-edges (face corners)
// that use them, grouped by lower endpoint: one structure serves every query
// that needs edge multiplicities (angle deficits, topology).
#pragma once

#include <vector>

#include "shapequery/types.hpp"

namespace shapequery::detail {

/// The half-edge leaving corner `corner` (position in MeshView::indices) for
/// the next corner of its face. key = 2 * upper endpoint + reversed, where
/// reversed is 1 when the half-edge runs from the upper to the lower endpoint.
struct HalfEdge {
  index_t key;
  index_t corner;
  index_t upper() const { return key >> 1; }
  bool reversed() const { return key & 1; }
};

struct EdgeTable {
  /// Half-edges whose lower endpoint is v are half_edges[bucket[v] .. bucket[v+1]),
  /// sorted by key, so the half-edges of one undirected edge are adjacent.
  std::vector<index_t> bucket;
  std::vector<HalfEdge> half_edges;

  /// Calls fn(lower, upper, first, last) once per undirected edge with its half-edges.
  template <class Fn>
  void for_each_edge(Fn&& fn) const {
    const index_t n = static_cast<index_t>(bucket.size()) - 1;
    for (index_t v = 0; v < n; ++v) {
      const HalfEdge* it = half_edges.data() + bucket[v];
      const HalfEdge* end = half_edges.data() + bucket[v + 1];
      while (it != end) {
        const index_t upper = it->upper();
        const HalfEdge* run = it;
        while (run != end && run->upper() == upper) ++run;
        fn(v, upper, it, run);
        it = run;
      }
    }
  }
};

/// Builds the edge table of a valid mesh in two counting passes (no hashing).
EdgeTable build_edge_table(const MeshView& mesh);

/// Position in MeshView::indices of the corner after `corner` in its face.
inline index_t next_corner(const MeshView& mesh, const std::vector<index_t>& face_of_corner,
                           index_t corner) {
  if (mesh.is_triangle_mesh()) return corner % 3 == 2 ? corner - 2 : corner + 1;
  const index_t f = face_of_corner[corner];
  return corner + 1 == mesh.offsets[f + 1] ? mesh.offsets[f] : corner + 1;
}

}  // namespace shapequery::detail
