// The closure check that mass_properties runs by default, in two parts: an
// edge fingerprint and a histogram of edge sources, both made during the
// integration pass (detail/mass_integrals.cpp), then the test that no
// directed edge repeats (detail/closure.cpp). Private to the library.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "shapequery/types.hpp"

namespace shapequery::detail {

// The edge fingerprint: h(a, b) = g(a) g(b) (g(b) - g(a)) with g a 64-bit mix,
// antisymmetric, so matched pairs (a, b), (b, a) cancel exactly (wrapping
// arithmetic); a cubic in the g's, nonzero for any unmatched edge set but
// with probability about 2^-64. Over a triangle's three edges it is the
// product (g(a) - g(b)) (g(b) - g(c)) (g(c) - g(a)).
inline std::uint64_t fingerprint_mix(index_t v) {
  std::uint64_t x = (static_cast<std::uint64_t>(v) ^ 0x5851F42D4C957F2Dull) * 0x9E3779B97F4A7C15ull;
  return x ^ (x >> 31);
}
inline std::uint64_t triangle_hash(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return (a - b) * (b - c) * (c - a);
}
inline std::uint64_t edge_hash(std::uint64_t ga, std::uint64_t gb) { return ga * gb * (gb - ga); }

/// Adds a face's directed edges (a, b) with a < b to the histogram of their sources.
template <class K>
inline void count_sources(std::uint32_t* sources, const index_t* face, K size) {
  const index_t k = size;
  for (index_t i = 0; i < k; ++i) {
    const index_t a = face[i], b = face[i + 1 < k ? i + 1 : 0];
    sources[a] += a < b;
  }
}

/// Whether the mesh is small enough for the 32-bit counts and targets of
/// directed_edges_unique (else the caller counts exactly).
bool fits_source_counts(const MeshView& mesh);

/// Whether a mesh with valid indices and a zero fingerprint (every directed
/// edge matched by its reverse, w.h.p.) is closed, edge-manifold and
/// consistently oriented, as vertex_links would count it, for a fraction of
/// its cost: it is when no directed edge (a, b) occurs twice and none is a
/// loop (a, a), for then every edge has exactly its two opposite directed
/// copies. The reverse of a repeated edge is repeated too, so only edges with
/// a < b need looking at: they are grouped by a (a parallel counting sort,
/// 32-bit counts and targets) and each vertex's short list of targets is
/// scanned for repeats. False also when the sizes do not fit 32 bits (the
/// caller then counts exactly).
/// `counted`: the histogram face_integrals made (per worker of worker_count(m)), or empty.
bool directed_edges_unique(const MeshView& mesh,
                           std::vector<std::unique_ptr<std::uint32_t[]>> counted);

}  // namespace shapequery::detail
