#include "detail/vertex_links.hpp"

#include <algorithm>
#include <memory>

#include "detail/disjoint_sets.hpp"
#include "detail/geometry.hpp"
#include "detail/parallel.hpp"

namespace shapequery::detail {

namespace {

// The corners of every vertex, grouped by a parallel counting sort, each as
// the previous and next vertex of its face (and the face, when asked): the
// per-vertex pass then reads its corners contiguously instead of chasing
// faces all over the index array.
struct LinkCorner {
  index_t prev, next;
};

struct VertexCorners {
  std::vector<index_t> first;              // n_vertices + 1
  std::unique_ptr<LinkCorner[]> corners;   // every slot is written
  std::unique_ptr<index_t[]> faces;        // the corner's face; only with faces
};

VertexCorners group_corners(const MeshView& mesh, bool with_faces) {
  const index_t n = mesh.n_vertices;
  const int workers = worker_count(mesh.n_faces);
  std::vector<std::vector<index_t>> cursor(static_cast<std::size_t>(workers));
  parallel_for(mesh.n_faces, workers, [&](int w, index_t begin, index_t end) {
    cursor[w].assign(static_cast<std::size_t>(n), 0);
    index_t* count = cursor[w].data();
    visit_faces(mesh, begin, end, [&](index_t, index_t, const index_t* face, auto size) {
      const index_t k = size;
      for (index_t i = 0; i < k; ++i) ++count[face[i]];
    });
  });
  VertexCorners grouped;
  grouped.first.resize(static_cast<std::size_t>(n) + 1);
  index_t running = 0;
  for (index_t v = 0; v < n; ++v) {
    grouped.first[v] = running;
    for (auto& c : cursor) {
      const index_t here = c[v];
      c[v] = running;
      running += here;
    }
  }
  grouped.first[n] = running;
  grouped.corners.reset(new LinkCorner[static_cast<std::size_t>(running)]);
  if (with_faces) grouped.faces.reset(new index_t[static_cast<std::size_t>(running)]);
  LinkCorner* out = grouped.corners.get();
  index_t* faces_out = grouped.faces.get();
  parallel_for(mesh.n_faces, workers, [&](int w, index_t begin, index_t end) {
    index_t* slot = cursor[w].data();
    visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      const index_t k = size;
      for (index_t i = 0; i < k; ++i) {
        const index_t at = slot[face[i]]++;
        out[at] = LinkCorner{face[i == 0 ? k - 1 : i - 1], face[i + 1 < k ? i + 1 : 0]};
        if (with_faces) faces_out[at] = f;
      }
    });
  });
  return grouped;
}

// One end of a link edge seen from the centre vertex: the neighbour, whether
// the face runs centre -> neighbour (outgoing) or neighbour -> centre, and the corner.
struct LinkEnd {
  index_t neighbour;
  index_t corner;  // position in the vertex's corner group
  bool outgoing;
};

struct Partial {
  index_t edges = 0, boundary_edges = 0, non_manifold_edges = 0;
  bool is_oriented = true;
  std::vector<index_t> boundary, face_pairs;
};

}  // namespace

VertexLinks vertex_links(const MeshView& mesh, const VertexLinksOptions& options) {
  const index_t n = mesh.n_vertices;
  const VertexCorners grouped = group_corners(mesh, options.face_pairs);

  VertexLinks links;
  links.degree.assign(static_cast<std::size_t>(n), 0);
  if (options.fans) links.fans.assign(static_cast<std::size_t>(n), 0);
  const int workers = worker_count(n, index_t{1} << 15);
  std::vector<Partial> partial(static_cast<std::size_t>(workers));

  parallel_for(n, workers, [&](int w, index_t begin, index_t end) {
    Partial& part = partial[w];
    std::vector<LinkEnd> ends;
    std::vector<index_t> unique, link_a, link_b;
    for (index_t v = begin; v < end; ++v) {
      const index_t offset = grouped.first[v];
      const LinkCorner* corners = grouped.corners.get() + offset;
      const index_t count = grouped.first[v + 1] - offset;
      if (count == 0) continue;
      ends.clear();
      for (index_t i = 0; i < count; ++i) {
        ends.push_back({corners[i].next, i, true});
        ends.push_back({corners[i].prev, i, false});
      }
      // Group the ends by neighbour: insertion sort for the usual handful.
      const auto before = [](const LinkEnd& x, const LinkEnd& y) {
        return x.neighbour < y.neighbour ||
               (x.neighbour == y.neighbour && x.corner < y.corner);
      };
      if (ends.size() > 32) {
        std::sort(ends.begin(), ends.end(), before);
      } else {
        for (std::size_t i = 1; i < ends.size(); ++i) {
          const LinkEnd x = ends[i];
          std::size_t j = i;
          while (j > 0 && before(x, ends[j - 1])) {
            ends[j] = ends[j - 1];
            --j;
          }
          ends[j] = x;
        }
      }
      index_t degree = 0;
      unique.clear();
      for (std::size_t i = 0; i < ends.size();) {
        const index_t u = ends[i].neighbour;
        std::size_t j = i;
        index_t out = 0, in = 0;
        for (; j < ends.size() && ends[j].neighbour == u; ++j) (ends[j].outgoing ? out : in) += 1;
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
            if (options.face_pairs)
              for (std::size_t k = i + 1; k < j; ++k) {
                part.face_pairs.push_back(grouped.faces[offset + ends[i].corner]);
                part.face_pairs.push_back(grouped.faces[offset + ends[k].corner]);
              }
          }
        }
        i = j;
      }
      links.degree[v] = degree;
      if (!options.fans) continue;
      // Fans: components of the link graph whose nodes are the neighbours and
      // whose edges are the corners (prev -- next).
      if (unique.size() == 1) {
        links.fans[v] = 1;
        continue;
      }
      DisjointSets sets(static_cast<index_t>(unique.size()));
      const auto local = [&](index_t u) {
        return static_cast<index_t>(std::lower_bound(unique.begin(), unique.end(), u) -
                                    unique.begin());
      };
      for (index_t i = 0; i < count; ++i) sets.unite(local(corners[i].prev), local(corners[i].next));
      std::int32_t fans = 0;
      for (index_t i = 0; i < static_cast<index_t>(unique.size()); ++i) fans += sets.is_root(i);
      links.fans[v] = fans;
    }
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

}  // namespace shapequery::detail
