#include "detail/closure.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "detail/parallel.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery::detail {

bool fits_source_counts(const MeshView& mesh) {
  using T = std::uint32_t;
  const index_t corners = mesh.is_triangle_mesh() ? 3 * mesh.n_faces : mesh.offsets[mesh.n_faces];
  return mesh.n_vertices < static_cast<index_t>(std::numeric_limits<T>::max() - 8) &&  // 8 pad values
         corners < static_cast<index_t>(std::numeric_limits<T>::max());
}

bool directed_edges_unique(const MeshView& mesh,
                           std::vector<std::unique_ptr<std::uint32_t[]>> counted) {
  using T = std::uint32_t;
  const index_t n = mesh.n_vertices;
  const index_t m = mesh.n_faces;
  const bool triangles = mesh.is_triangle_mesh();
  if (!fits_source_counts(mesh)) return false;
  const index_t* indices = mesh.indices;
  // fn(a, b) on every directed edge of faces [begin, end); false on a loop.
  const auto edges = [&](index_t begin, index_t end, auto&& fn) {
    bool loop = false;
    if (triangles) {
      for (index_t f = begin; f < end; ++f) {
        const index_t* face = indices + 3 * f;
        const index_t a = face[0], b = face[1], c = face[2];
        loop |= (a == b) | (b == c) | (c == a);
        fn(a, b), fn(b, c), fn(c, a);
      }
    } else {
      for (index_t f = begin; f < end; ++f) {
        const index_t* face = indices + mesh.offsets[f];
        const index_t k = mesh.offsets[f + 1] - mesh.offsets[f];
        for (index_t i = 0; i < k; ++i) {
          const index_t a = face[i], b = face[i + 1 < k ? i + 1 : 0];
          loop |= a == b;
          fn(a, b);
        }
      }
    }
    return !loop;
  };
  const int workers = worker_count(m);
  std::vector<char> ok(static_cast<std::size_t>(std::max(workers, 1)), 1);
  // The targets of the edges (a, b) with a < b, grouped by their source a.
  const auto count_sources_of = [&](int, index_t begin, index_t end, T* sources) {
    edges(begin, end, [sources](index_t a, index_t b) { sources[a] += a < b; });
  };
  CountingSort<T> by_source = counted.size() == static_cast<std::size_t>(workers)
                                  ? CountingSort<T>(m, n, std::move(counted))
                                  : CountingSort<T>(m, workers, n, count_sources_of);
  std::unique_ptr<T[]> target(new T[static_cast<std::size_t>(by_source.total()) + 1]);
  T* out = target.get();
  by_source.place([&](int w, index_t begin, index_t end, T* slot) {
    ok[w] = edges(begin, end, [slot, out](index_t a, index_t b) {
      if (a < b) out[slot[a]++] = static_cast<T>(b);
    });
  });
  const std::vector<T>& first = by_source.starts();
  if (!std::all_of(ok.begin(), ok.end(), [](char u) { return u != 0; })) return false;
  const int vworkers = worker_count(n, index_t{1} << 15);
  // Repeats in each vertex's targets: a handful each, compared pairwise in a
  // row of 8 padded with distinct values no target has (branch-free), or
  // sorted when longer.
  std::vector<char> unique(static_cast<std::size_t>(vworkers), 1);
  parallel_for(n, vworkers, [&](int w, index_t begin, index_t end) {
    std::vector<T> buffer;
    bool repeat = false;
    for (index_t v = begin; v < end && !repeat; ++v) {
      const T* t = out + first[v];
      const index_t count = first[v + 1] - first[v];
      if (count < 2) continue;
      if (count == 2) {
        repeat = t[0] == t[1];
      } else if (count == 3) {
        repeat = (t[0] == t[1]) | (t[1] == t[2]) | (t[0] == t[2]);
      } else if (count <= 8) {
        T r[8];
        for (int i = 0; i < 8; ++i) r[i] = static_cast<T>(std::numeric_limits<T>::max() - i);
        for (index_t i = 0; i < count; ++i) r[i] = t[i];
        for (int i = 1; i < 8; ++i)
          for (int j = 0; j < i; ++j) repeat |= r[i] == r[j];
      } else {
        buffer.assign(t, t + count);
        std::sort(buffer.begin(), buffer.end());
        repeat = std::adjacent_find(buffer.begin(), buffer.end()) != buffer.end();
      }
    }
    unique[w] = !repeat;
  });
  return std::all_of(unique.begin(), unique.end(), [](char u) { return u != 0; });
}

}  // namespace shapequery::detail
