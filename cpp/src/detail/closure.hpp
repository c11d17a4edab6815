// The closure check that mass_properties runs by default, in two parts: an
// edge fingerprint and the directed edges bucketed by source block, both made
// during the integration pass (detail/mass_integrals.cpp), then the test that
// no directed edge repeats (detail/closure.cpp). Private to the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "detail/scratch.hpp"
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

/// The directed edges (a, b) with a < b of one worker's faces, as keys
/// a << 32 | b, bucketed by blocks of a (a >> shift) as they are made: the
/// writes go to a few hundred sequential streams instead of random rows, and
/// each block's keys, checked on their own, fit in the L2 (at most
/// 2^block_bits sources). A block's keys sit in chunks of 512 taken from
/// large scratch slabs as it fills, so however unevenly the sources fall
/// (a subdivided mesh numbers its old vertices first, and they have twice
/// the sources) nothing is copied. Made during the integration pass, so the
/// closure check adds no pass over the faces. Needs fits_edge_keys.
class EdgeBlocks {
 public:
  static constexpr int block_bits = 12;  ///< at least 4096 sources a block
  static constexpr index_t max_blocks = 2048;
  static constexpr std::size_t chunk = 512;  ///< keys a chunk (4 KiB)

  /// Blocks for sources [0, n_vertices), a first slab for about `expected_keys` keys.
  EdgeBlocks(index_t n_vertices, index_t expected_keys);
  /// Adds the directed edges (a, b), a < b, of a face; notes loops (a, a).
  template <class K>
  void add_face(const index_t* face, K size) {
    const index_t k = size;
    for (index_t i = 0; i < k; ++i) {
      const index_t a = face[i], b = face[i + 1 < k ? i + 1 : 0];
      loop_ |= a == b;
      if (a < b) {
        const auto blk = static_cast<std::size_t>(a >> shift_);
        std::uint64_t*& end = end_[blk];
        if (end == limit_[blk]) end = new_chunk(blk);
        *end++ = static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint64_t>(b);
      }
    }
  }
  int shift() const { return shift_; }
  bool has_loop() const { return loop_; }
  index_t n_blocks() const { return static_cast<index_t>(end_.size()); }
  /// Keys in block `blk`.
  std::size_t keys(index_t blk) const {
    const auto& list = chunks_[static_cast<std::size_t>(blk)];
    return list.empty() ? 0
                        : (list.size() - 1) * chunk +
                              static_cast<std::size_t>(end_[static_cast<std::size_t>(blk)] - list.back());
  }
  /// fn(key) on the keys of block `blk`, in the order they came.
  template <class Fn>
  void for_each_key(index_t blk, Fn&& fn) const {
    const auto& list = chunks_[static_cast<std::size_t>(blk)];
    for (std::size_t c = 0; c < list.size(); ++c) {
      const std::uint64_t* end = c + 1 < list.size() ? list[c] + chunk : end_[static_cast<std::size_t>(blk)];
      for (const std::uint64_t* p = list[c]; p != end; ++p) fn(*p);
    }
  }

 private:
  std::uint64_t* new_chunk(std::size_t blk);

  int shift_;
  bool loop_ = false;
  std::vector<std::uint64_t*> end_, limit_;            // per block: next free key, end of its chunk
  std::vector<std::vector<std::uint64_t*>> chunks_;    // per block: its chunks, in order
  std::vector<ScratchArray<std::uint64_t>> slabs_;
  std::uint64_t* free_ = nullptr;                      // the unused rest of the last slab
  std::size_t free_chunks_ = 0, slab_chunks_;
};

/// Whether the mesh is small enough for the 32-bit keys of EdgeBlocks (else
/// the caller counts exactly).
bool fits_edge_keys(const MeshView& mesh);

/// Whether a mesh with valid indices and a zero fingerprint (every directed
/// edge matched by its reverse, w.h.p.) is closed, edge-manifold and
/// consistently oriented, as vertex_links would count it, for a fraction of
/// its cost: it is when no directed edge (a, b) occurs twice and none is a
/// loop (a, a), for then every edge has exactly its two opposite directed
/// copies. The reverse of a repeated edge is repeated too, so only edges with
/// a < b need looking at: each block of sources (EdgeBlocks) is grouped by
/// source with a counting sort in cache and each vertex's short list of
/// targets is scanned for repeats, the blocks in parallel. False also when
/// the sizes do not fit 32 bits (the caller then counts exactly).
/// `made`: the blocks face_integrals made, one per worker (empty: false, the caller counts exactly).
bool directed_edges_unique(const MeshView& mesh, std::vector<EdgeBlocks> made);

}  // namespace shapequery::detail
