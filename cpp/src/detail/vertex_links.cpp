#include "detail/vertex_links.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>

#include "detail/atan2_batch.hpp"
#include "detail/geometry.hpp"
#include "detail/parallel.hpp"

namespace shapequery::detail {

namespace {

// The corners of every vertex, grouped by a parallel counting sort, each as
// the previous and next vertex of its face (and the face, when asked): the
// per-vertex pass then reads its corners contiguously instead of chasing
// faces all over the index array. Vertex ids are stored as T: 32 bits when
// they fit, which halves the traffic of the two passes that dominate.
template <class T>
struct Slot {  // a corner as its vertex sees it
  T prev, next;
};

template <class S>
struct VertexCorners {
  std::vector<index_t> first;         // n_vertices + 1
  ScratchArray<S> slots;              // every slot is written
  ScratchArray<index_t> faces;        // the corner's face; only with faces
};

template <class S>
VertexCorners<S> group_corners(const MeshView& mesh, bool with_faces) {
  CountingSort<index_t> by_vertex(
      mesh.n_faces, worker_count(mesh.n_faces), mesh.n_vertices,
      [&](int, index_t begin, index_t end, index_t* count) {
        visit_faces(mesh, begin, end, [&](index_t, index_t, const index_t* face, auto size) {
          const index_t k = size;
          for (index_t i = 0; i < k; ++i) ++count[face[i]];
        });
      });
  VertexCorners<S> grouped;
  const auto n_corners = static_cast<std::size_t>(by_vertex.total());
  grouped.slots = ScratchArray<S>(n_corners, /*zeroed=*/false);
  if (with_faces) grouped.faces = ScratchArray<index_t>(n_corners, /*zeroed=*/false);
  S* out = grouped.slots.get();
  index_t* faces_out = grouped.faces.get();
  using T = decltype(S::prev);
  by_vertex.place([&](int, index_t begin, index_t end, index_t* slot) {
    visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      const index_t k = size;
      for (index_t i = 0; i < k; ++i) {
        S& to = out[slot[face[i]]++];
        to.prev = static_cast<T>(face[i == 0 ? k - 1 : i - 1]);
        to.next = static_cast<T>(face[i + 1 < k ? i + 1 : 0]);
        if (with_faces) faces_out[&to - out] = f;
      }
    });
  });
  grouped.first = std::move(by_vertex.starts());
  return grouped;
}

template <class X>
void insertion_sort(X* first, X* last) {
  for (X* i = first + 1; i < last; ++i) {
    const X x = *i;
    X* j = i;
    while (j > first && x < *(j - 1)) {
      *j = *(j - 1);
      --j;
    }
    *j = x;
  }
}

struct Partial {
  index_t edges = 0, boundary_edges = 0, non_manifold_edges = 0;
  bool is_oriented = true;
  std::vector<index_t> boundary, face_pairs;
};

template <class S>
VertexLinks links_of(const MeshView& mesh, const VertexLinksOptions& options) {
  using T = decltype(S::prev);
  const index_t n = mesh.n_vertices;
  const VertexCorners<S> grouped = group_corners<S>(mesh, options.face_pairs);

  VertexLinks links;
  links.degree.assign(static_cast<std::size_t>(n), 0);
  const bool angles = options.triangle_angles && mesh.is_triangle_mesh();
  if (angles) links.angle_sums.assign(static_cast<std::size_t>(n), 0.0);
  links.corners.resize(static_cast<std::size_t>(n));
  for (index_t v = 0; v < n; ++v) links.corners[v] = grouped.first[v + 1] - grouped.first[v];

  if (options.fans) links.fans.assign(static_cast<std::size_t>(n), 0);
  const int workers = worker_count(n, index_t{1} << 15);
  std::vector<Partial> partial(static_cast<std::size_t>(workers));

  parallel_for(n, workers, [&](int w, index_t begin, index_t end) {
    Partial& part = partial[w];
    // One key per end of a link edge: 2 * neighbour + 1 if the face runs from
    // the centre to the neighbour. Sorted, the ends of one edge are adjacent.
    std::vector<std::uint64_t> keys;
    std::vector<index_t> unique, parent;
    // Corner angles wait here for one vectorised atan2 over many vertices.
    constexpr int batch = 64;
    double ys[batch], xs[batch], thetas[batch];
    index_t owner[batch];
    int pending = 0;
    const auto flush = [&] {
      atan2_batch(ys, xs, thetas, pending);
      for (int i = 0; i < pending; ++i) links.angle_sums[owner[i]] += thetas[i];
      pending = 0;
    };
    std::vector<std::pair<index_t, index_t>> by_neighbour;  // (neighbour, face): face pairs only
    for (index_t v = begin; v < end; ++v) {
      const index_t offset = grouped.first[v];
      const S* link = grouped.slots.get() + offset;
      const index_t count = grouped.first[v + 1] - offset;
      if (count == 0) continue;
      if (angles) {
        // The angle at v between the edges to next and prev, as corner_angles
        // has it; a zero-length edge makes the corner share what its triangle
        // leaves: pi/2 (one coincident neighbour) or pi/3 (all three coincide).
        const double* vx = mesh.vertices;
        const Vec3 here = position(vx, v);
        double shared = 0;
        for (index_t i = 0; i < count; ++i) {
          const index_t ahead = offset + i + 32;
          if (ahead < grouped.first[n]) {
            __builtin_prefetch(vx + 3 * static_cast<index_t>(grouped.slots[ahead].prev));
            __builtin_prefetch(vx + 3 * static_cast<index_t>(grouped.slots[ahead].next));
          }
          const Vec3 a = position(vx, static_cast<index_t>(link[i].next)) - here;
          const Vec3 b = position(vx, static_cast<index_t>(link[i].prev)) - here;
          const double aa = dot(a, a), bb = dot(b, b);
          if (aa == 0 || bb == 0) {
            shared += (aa == 0 && bb == 0) ? pi / 3 : pi / 2;
            continue;
          }
          ys[pending] = norm(cross(a, b));
          xs[pending] = dot(a, b);
          owner[pending] = v;
          if (++pending == batch) flush();
        }
        links.angle_sums[v] += shared;
      }
      // The usual vertex, inside a manifold, consistently wound: its next and
      // previous neighbours are the same set, each once. Two small sorts tell.
      bool interior = false;
      index_t degree = 0;
      if (count <= 16) {
        T next[16], prev[16];
        for (index_t i = 0; i < count; ++i) {
          next[i] = link[i].next;
          prev[i] = link[i].prev;
        }
        insertion_sort(next, next + count);
        insertion_sort(prev, prev + count);
        interior = true;
        for (index_t i = 0; i < count && interior; ++i)
          interior = next[i] == prev[i] && static_cast<index_t>(next[i]) != v &&
                     (i == 0 || next[i] != next[i - 1]);
        if (interior) {
          degree = count;  // every edge at v has two faces, one each way
          unique.assign(next, next + count);
          for (index_t i = 0; i < count; ++i) part.edges += static_cast<index_t>(next[i]) > v;
        }
      }
      if (!interior) {
        keys.resize(static_cast<std::size_t>(2 * count));
        for (index_t i = 0; i < count; ++i) {
          keys[2 * i] = 2 * static_cast<std::uint64_t>(link[i].prev);          // prev -> v
          keys[2 * i + 1] = 2 * static_cast<std::uint64_t>(link[i].next) + 1;  // v -> next
        }
        if (keys.size() > 32) std::sort(keys.begin(), keys.end());
        else insertion_sort(keys.data(), keys.data() + keys.size());

        unique.clear();
        for (std::size_t i = 0; i < keys.size();) {
          const auto u = static_cast<index_t>(keys[i] >> 1);
          std::size_t j = i;
          index_t out = 0, in = 0;
          for (; j < keys.size() && static_cast<index_t>(keys[j] >> 1) == u; ++j)
            (keys[j] & 1 ? out : in) += 1;
          unique.push_back(u);
          if (u == v) {
            // An edge (v, v): each of its half-edges shows up at both ends.
            degree += 2;
            ++part.edges;
            const index_t faces = (out + in) / 2;
            if (faces == 1) ++part.boundary_edges;
            if (faces > 2) ++part.non_manifold_edges;
          } else {
            degree += 1;
            if (out > 1 || in > 1) part.is_oriented = false;
            if (u > v) {  // each edge is counted at its lower end
              ++part.edges;
              const index_t faces = out + in;
              if (faces == 1) {
                ++part.boundary_edges;
                if (options.fans) {
                  part.boundary.push_back(v);
                  part.boundary.push_back(u);
                }
              } else if (faces > 2) {
                ++part.non_manifold_edges;
              }
            }
          }
          i = j;
        }
      }
      links.degree[v] = degree;

      if (options.face_pairs) {
        // Faces sharing an edge (v, u) with u > v: each corner of v is on the
        // edges to its prev and its next.
        by_neighbour.clear();
        for (index_t i = 0; i < count; ++i) {
          const index_t face = grouped.faces[offset + i];
          for (int end_of = 0; end_of < 2; ++end_of) {
            const auto u = static_cast<index_t>(end_of ? link[i].next : link[i].prev);
            if (u > v) by_neighbour.emplace_back(u, face);
          }
        }
        std::sort(by_neighbour.begin(), by_neighbour.end());
        for (std::size_t i = 0; i < by_neighbour.size();) {
          std::size_t j = i + 1;
          for (; j < by_neighbour.size() && by_neighbour[j].first == by_neighbour[i].first; ++j) {
            part.face_pairs.push_back(by_neighbour[i].second);
            part.face_pairs.push_back(by_neighbour[j].second);
          }
          i = j;
        }
      }
      if (!options.fans) continue;
      // Fans: components of the link graph whose nodes are the neighbours and
      // whose edges are the corners (prev -- next).
      if (unique.size() == 1) {
        links.fans[v] = 1;
        continue;
      }
      // A small union-find over the neighbours, in a buffer the worker reuses.
      parent.resize(unique.size());
      for (std::size_t i = 0; i < unique.size(); ++i) parent[i] = static_cast<index_t>(i);
      const auto root = [&](index_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      const auto local = [&](T u) {
        return static_cast<index_t>(
            std::lower_bound(unique.begin(), unique.end(), static_cast<index_t>(u)) -
            unique.begin());
      };
      std::int32_t fans = static_cast<std::int32_t>(unique.size());
      for (index_t i = 0; i < count; ++i) {
        const index_t a = root(local(link[i].prev)), b = root(local(link[i].next));
        if (a != b) {
          parent[a < b ? b : a] = a < b ? a : b;
          --fans;
        }
      }
      links.fans[v] = fans;
    }
    if (pending) flush();
  });

  for (Partial& part : partial) {
    links.edges += part.edges;
    links.boundary_edges += part.boundary_edges;
    links.non_manifold_edges += part.non_manifold_edges;
    links.is_oriented = links.is_oriented && part.is_oriented;
    links.boundary.insert(links.boundary.end(), part.boundary.begin(), part.boundary.end());
    links.face_pairs.insert(links.face_pairs.end(), part.face_pairs.begin(),
                            part.face_pairs.end());
  }
  return links;
}

}  // namespace

VertexLinks vertex_links(const MeshView& mesh, const VertexLinksOptions& options) {
  const bool narrow = mesh.n_vertices <= std::numeric_limits<std::uint32_t>::max();
  return narrow ? links_of<Slot<std::uint32_t>>(mesh, options)
                : links_of<Slot<index_t>>(mesh, options);
}

}  // namespace shapequery::detail
