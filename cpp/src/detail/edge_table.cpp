#include "detail/edge_table.hpp"

#include <algorithm>

#include "detail/geometry.hpp"

namespace shapequery::detail {

EdgeTable build_edge_table(const MeshView& mesh) {
  EdgeTable table;
  table.bucket.assign(static_cast<std::size_t>(mesh.n_vertices) + 1, 0);
  index_t* bucket = table.bucket.data();

  // Pass 1: count half-edges per lower endpoint (shifted by one for the prefix sum).
  visit_faces(mesh, [&](index_t, index_t, const index_t* face, auto size) {
    const index_t k = size;
    for (index_t i = 0; i < k; ++i) {
      const index_t a = face[i], b = face[i + 1 < k ? i + 1 : 0];
      ++bucket[(a < b ? a : b) + 1];
    }
  });
  for (index_t v = 0; v < mesh.n_vertices; ++v) bucket[v + 1] += bucket[v];

  // Pass 2: scatter, using a moving cursor per bucket.
  table.half_edges.resize(static_cast<std::size_t>(bucket[mesh.n_vertices]));
  std::vector<index_t> cursor(table.bucket.begin(), table.bucket.end() - 1);
  HalfEdge* out = table.half_edges.data();
  visit_faces(mesh, [&](index_t, index_t begin, const index_t* face, auto size) {
    const index_t k = size;
    for (index_t i = 0; i < k; ++i) {
      const index_t a = face[i], b = face[i + 1 < k ? i + 1 : 0];
      const bool reversed = b < a;
      const index_t lower = reversed ? b : a, upper = reversed ? a : b;
      out[cursor[lower]++] = HalfEdge{2 * upper + (reversed ? 1 : 0), begin + i};
    }
  });

  // Sort each bucket by key; buckets hold a handful of entries on real meshes.
  const auto by_key = [](const HalfEdge& x, const HalfEdge& y) {
    return x.key < y.key || (x.key == y.key && x.corner < y.corner);
  };
  for (index_t v = 0; v < mesh.n_vertices; ++v) {
    HalfEdge* first = out + bucket[v];
    HalfEdge* last = out + bucket[v + 1];
    if (last - first > 32) {
      std::sort(first, last, by_key);
      continue;
    }
    for (HalfEdge* i = first + 1; i < last; ++i) {
      const HalfEdge x = *i;
      HalfEdge* j = i;
      while (j > first && by_key(x, *(j - 1))) {
        *j = *(j - 1);
        --j;
      }
      *j = x;
    }
  }
  return table;
}

}  // namespace shapequery::detail
