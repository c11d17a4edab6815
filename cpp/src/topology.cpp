#include "shapequery/topology.hpp"

#include <vector>

#include "detail/disjoint_sets.hpp"
#include "detail/edge_table.hpp"
#include "detail/geometry.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {

Topology topology(const MeshView& mesh) {
  check_mesh(mesh);
  Topology t;
  const index_t n = mesh.n_vertices;
  const index_t m = mesh.n_faces;
  const index_t n_corners = mesh.n_corners();
  t.faces = m;

  // Vertex-connected components: unite the vertices of every face.
  detail::DisjointSets vertex_sets(n);
  std::vector<char> referenced(static_cast<std::size_t>(n), 0);
  std::vector<index_t> face_of_corner;
  if (!mesh.is_triangle_mesh()) face_of_corner.resize(static_cast<std::size_t>(n_corners));
  detail::visit_faces(mesh, [&](index_t f, index_t begin, const index_t* face, auto size) {
    const index_t k = size;
    referenced[face[0]] = 1;
    for (index_t i = 1; i < k; ++i) {
      referenced[face[i]] = 1;
      vertex_sets.unite(face[0], face[i]);
    }
    if constexpr (!detail::is_triangle_size<decltype(size)>)
      for (index_t i = 0; i < k; ++i) face_of_corner[begin + i] = f;
  });
  const auto face_of = [&](index_t corner) {
    return mesh.is_triangle_mesh() ? corner / 3 : face_of_corner[corner];
  };

  // Dense component labels in order of first vertex.
  std::vector<index_t> label(static_cast<std::size_t>(n), -1);
  for (index_t v = 0; v < n; ++v) {
    if (!referenced[v]) {
      ++t.unreferenced_vertices;
      continue;
    }
    ++t.vertices;
    const index_t root = vertex_sets.find(v);
    if (label[root] < 0) label[root] = t.components++;
    label[v] = label[root];
  }
  std::vector<index_t> comp_vertices(t.components, 0), comp_edges(t.components, 0),
      comp_faces(t.components, 0), comp_loops(t.components, 0);
  for (index_t v = 0; v < n; ++v)
    if (referenced[v]) ++comp_vertices[label[v]];
  t.face_components.resize(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f) {
    t.face_components[f] = label[mesh.indices[mesh.face_begin(f)]];
    ++comp_faces[t.face_components[f]];
  }

  // One sweep over the undirected edges answers the edge questions; corners are
  // united into fans (through the edges at their vertex) and faces into
  // edge-connected components on the way.
  const detail::EdgeTable table = detail::build_edge_table(mesh);
  detail::DisjointSets boundary_sets(n);
  detail::DisjointSets corner_sets(n_corners);
  detail::DisjointSets face_sets(m);
  std::vector<char> on_boundary(static_cast<std::size_t>(n), 0);
  table.for_each_edge([&](index_t lower, index_t upper, const detail::HalfEdge* first,
                          const detail::HalfEdge* last) {
    ++t.edges;
    ++comp_edges[label[lower]];
    const index_t faces_here = last - first;
    if (faces_here == 1) {
      ++t.boundary_edges;
      boundary_sets.unite(lower, upper);
      on_boundary[lower] = on_boundary[upper] = 1;
    } else if (faces_here > 2) {
      ++t.non_manifold_edges;
    }
    index_t forward = 0, backward = 0;
    index_t lower_corner0 = -1, upper_corner0 = -1;
    const index_t face0 = face_of(first->corner);
    for (const detail::HalfEdge* h = first; h != last; ++h) {
      (h->reversed() ? backward : forward) += 1;
      face_sets.unite(face0, face_of(h->corner));
      // The half-edge leaves h->corner; the corner at the other end is the next one.
      const index_t next = detail::next_corner(mesh, face_of_corner, h->corner);
      const index_t at_lower = h->reversed() ? next : h->corner;
      const index_t at_upper = h->reversed() ? h->corner : next;
      if (lower_corner0 < 0) {
        lower_corner0 = at_lower;
        upper_corner0 = at_upper;
      }
      corner_sets.unite(lower_corner0, at_lower);
      corner_sets.unite(upper_corner0, at_upper);
      if (lower == upper) corner_sets.unite(lower_corner0, upper_corner0);
    }
    if (forward > 1 || backward > 1) t.is_oriented = false;
  });

  // Fans: corner-set roots per vertex (corners are only ever united with corners
  // of the same vertex, so each root belongs to its vertex).
  std::vector<index_t> fans(static_cast<std::size_t>(n), 0);
  for (index_t c = 0; c < n_corners; ++c)
    if (corner_sets.is_root(c)) ++fans[mesh.indices[c]];
  for (index_t v = 0; v < n; ++v)
    if (fans[v] > 1) ++t.non_manifold_vertices;

  for (index_t v = 0; v < n; ++v)
    if (on_boundary[v] && boundary_sets.is_root(v)) {
      ++t.boundary_loops;
      ++comp_loops[label[v]];
    }
  for (index_t f = 0; f < m; ++f)
    if (face_sets.is_root(f)) ++t.edge_connected_components;

  t.euler_characteristic = t.vertices - t.edges + t.faces;
  t.is_edge_manifold = t.non_manifold_edges == 0;
  t.is_vertex_manifold = t.non_manifold_vertices == 0;
  t.is_closed = m > 0 && t.boundary_edges == 0 && t.non_manifold_edges == 0;
  t.has_genus = t.is_edge_manifold && t.is_vertex_manifold && t.is_oriented;
  if (t.has_genus) {
    index_t twice_genus = 0;
    for (index_t c = 0; c < t.components; ++c)
      twice_genus += 2 - (comp_vertices[c] - comp_edges[c] + comp_faces[c]) - comp_loops[c];
    t.genus = twice_genus / 2;
  }
  return t;
}

}  // namespace shapequery
