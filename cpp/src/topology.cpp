#include "shapequery/topology.hpp"

#include <vector>

#include "detail/disjoint_sets.hpp"
#include "detail/geometry.hpp"
#include "detail/parallel.hpp"
#include "detail/vertex_links.hpp"
#include "detail/checks.hpp"

namespace shapequery {

Topology topology(const MeshView& mesh) {
  detail::check_mesh_layout(mesh);
  Topology t;
  const index_t n = mesh.n_vertices;
  const index_t m = mesh.n_faces;
  t.faces = m;

  const detail::VertexLinks links = detail::vertex_links(mesh, {/*fans=*/true});
  const auto referenced = [&](index_t v) { return links.corners[v] > 0; };

  // Vertex-connected components: unite the vertices of every face, on all cores.
  detail::ConcurrentDisjointSets vertex_sets(n);
  detail::parallel_for(m, detail::worker_count(m), [&](int, index_t begin, index_t end) {
    detail::visit_face_indices(mesh, begin, end, [&](index_t, index_t, const index_t* face, auto size) {
      const index_t k = size;
      for (index_t i = 1; i < k; ++i) vertex_sets.unite(face[0], face[i]);
    });
  });
  // Dense component labels in order of first vertex.
  std::vector<index_t> label(static_cast<std::size_t>(n), -1);
  for (index_t v = 0; v < n; ++v) {
    if (!referenced(v)) {
      ++t.unreferenced_vertices;
      continue;
    }
    ++t.vertices;
    const index_t root = vertex_sets.find(v);
    if (label[root] < 0) label[root] = t.components++;
    label[v] = label[root];
  }
  t.face_components.resize(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f) t.face_components[f] = label[mesh.indices[mesh.face_begin(f)]];

  t.edges = links.edges;
  t.boundary_edges = links.boundary_edges;
  t.non_manifold_edges = links.non_manifold_edges;
  t.is_oriented = links.is_oriented;
  for (index_t v = 0; v < n; ++v) t.non_manifold_vertices += links.fans[v] > 1;

  // Boundary loops: components of the graph of boundary edges.
  detail::DisjointSets boundary_sets(n);
  std::vector<char> on_boundary(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < links.boundary.size(); i += 2) {
    boundary_sets.unite(links.boundary[i], links.boundary[i + 1]);
    on_boundary[links.boundary[i]] = on_boundary[links.boundary[i + 1]] = 1;
  }

  // Per component: chi_c = V_c - E_c + F_c (E_c = half the degrees) and its loops.
  std::vector<index_t> twice_chi(t.components, 0), loops(t.components, 0);
  for (index_t v = 0; v < n; ++v) {
    if (!referenced(v)) continue;
    twice_chi[label[v]] += 2 - links.degree[v];
    if (on_boundary[v] && boundary_sets.is_root(v)) {
      ++t.boundary_loops;
      ++loops[label[v]];
    }
  }
  for (index_t f = 0; f < m; ++f) twice_chi[t.face_components[f]] += 2;

  // Faces around a manifold vertex form one fan, so vertex- and edge-connected
  // components differ only where a vertex is non-manifold: unite faces through
  // their shared edges only then.
  if (t.non_manifold_vertices == 0) {
    t.edge_connected_components = t.components;
  } else {
    const detail::VertexLinks pairs = detail::vertex_links(mesh, {false, /*face_pairs=*/true});
    detail::DisjointSets face_sets(m);
    for (std::size_t i = 0; i < pairs.face_pairs.size(); i += 2)
      face_sets.unite(pairs.face_pairs[i], pairs.face_pairs[i + 1]);
    for (index_t f = 0; f < m; ++f) t.edge_connected_components += face_sets.is_root(f);
  }

  t.euler_characteristic = t.vertices - t.edges + t.faces;
  t.is_edge_manifold = t.non_manifold_edges == 0;
  t.is_vertex_manifold = t.non_manifold_vertices == 0;
  t.is_closed = m > 0 && t.boundary_edges == 0 && t.non_manifold_edges == 0;
  t.has_genus = t.is_edge_manifold && t.is_vertex_manifold && t.is_oriented;
  if (t.has_genus) {
    index_t twice_genus = 0;
    for (index_t c = 0; c < t.components; ++c) twice_genus += 2 - twice_chi[c] / 2 - loops[c];
    t.genus = twice_genus / 2;
  }
  return t;
}

}  // namespace shapequery
