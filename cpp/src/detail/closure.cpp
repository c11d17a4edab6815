#include "detail/closure.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "detail/parallel.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery::detail {

bool fits_edge_keys(const MeshView& mesh) {
  using T = std::uint32_t;
  const index_t corners = mesh.is_triangle_mesh() ? 3 * mesh.n_faces : mesh.offsets[mesh.n_faces];
  return mesh.n_vertices < static_cast<index_t>(std::numeric_limits<T>::max() - 8) &&  // 8 pad values
         corners < static_cast<index_t>(std::numeric_limits<T>::max());
}

EdgeBlocks::EdgeBlocks(index_t n_vertices, index_t expected_keys) : shift_(block_bits) {
  while ((n_vertices >> shift_) >= max_blocks) ++shift_;
  const auto n_blocks = static_cast<std::size_t>(n_vertices > 0 ? ((n_vertices - 1) >> shift_) + 1 : 1);
  end_.assign(n_blocks, nullptr);
  limit_.assign(n_blocks, nullptr);
  chunks_.resize(n_blocks);
  // The keys, and a half-empty last chunk a block on average.
  slab_chunks_ = static_cast<std::size_t>(expected_keys) / chunk + n_blocks / 2 + 1;
}

std::uint64_t* EdgeBlocks::new_chunk(std::size_t blk) {
  if (free_chunks_ == 0) {
    // Later slabs a quarter of the first: only a skewed mesh needs them.
    const std::size_t chunks = slabs_.empty() ? slab_chunks_ : slab_chunks_ / 4 + 1;
    slabs_.emplace_back(chunks * chunk, /*zeroed=*/false);
    free_ = slabs_.back().get();
    free_chunks_ = chunks;
  }
  std::uint64_t* c = free_;
  free_ += chunk;
  --free_chunks_;
  chunks_[blk].push_back(c);
  limit_[blk] = c + chunk;
  return c;
}

bool directed_edges_unique(const MeshView& mesh, std::vector<EdgeBlocks> made) {
  using T = std::uint32_t;
  if (!fits_edge_keys(mesh)) return false;
  const index_t m = mesh.n_faces;
  if (made.empty()) return false;  // not collected: the caller counts exactly
  for (const EdgeBlocks& e : made)
    if (e.has_loop()) return false;
  const int shift = made.front().shift();
  const index_t n_blocks = made.front().n_blocks();
  const index_t block_size = index_t{1} << shift;
  // Repeats in each vertex's targets: a handful each, compared pairwise in a
  // row of 8 padded with distinct values no target has (branch-free), or
  // sorted when longer. The block's sources are grouped by a counting sort
  // whose counts and targets stay in cache.
  const int workers = worker_count(3 * m / 2, index_t{1} << 16);
  std::vector<char> unique(static_cast<std::size_t>(workers), 1);
  parallel_for(n_blocks, workers, [&](int w, index_t block_begin, index_t block_end) {
    std::vector<T> first(static_cast<std::size_t>(block_size) + 1), target, buffer;
    bool repeat = false;
    for (index_t blk = block_begin; blk < block_end && !repeat; ++blk) {
      const index_t base = blk << shift;
      std::fill(first.begin(), first.end(), T{0});
      std::size_t keys = 0;
      for (const EdgeBlocks& e : made) {
        keys += e.keys(blk);
        e.for_each_key(blk, [&](std::uint64_t key) { ++first[static_cast<std::size_t>((key >> 32) - base) + 1]; });
      }
      for (index_t i = 0; i < block_size; ++i) first[i + 1] += first[i];
      target.resize(keys);
      for (const EdgeBlocks& e : made)
        e.for_each_key(blk, [&](std::uint64_t key) {
          target[first[static_cast<std::size_t>((key >> 32) - base)]++] = static_cast<T>(key);
        });
      // first[i] is now where source i's targets end; they start at first[i - 1].
      T start = 0;
      for (index_t i = 0; i < block_size && !repeat; ++i) {
        const T* t = target.data() + start;
        const index_t count = first[i] - start;
        start = first[i];
        if (count < 2) continue;
        if (count == 2) {
          repeat = t[0] == t[1];
        } else if (count == 3) {
          repeat = (t[0] == t[1]) | (t[1] == t[2]) | (t[0] == t[2]);
        } else if (count <= 8) {
          T r[8];
          for (int j = 0; j < 8; ++j) r[j] = static_cast<T>(std::numeric_limits<T>::max() - j);
          for (index_t j = 0; j < count; ++j) r[j] = t[j];
          for (int j = 1; j < 8; ++j)
            for (int q = 0; q < j; ++q) repeat |= r[j] == r[q];
        } else {
          buffer.assign(t, t + count);
          std::sort(buffer.begin(), buffer.end());
          repeat = std::adjacent_find(buffer.begin(), buffer.end()) != buffer.end();
        }
      }
    }
    unique[w] = !repeat;
  });
  return std::all_of(unique.begin(), unique.end(), [](char u) { return u != 0; });
}

}  // namespace shapequery::detail
