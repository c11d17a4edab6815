#include "common.hpp"
#include "shapequery/topology.hpp"

namespace shapequery::bindings {

void bind_topology(py::module_& m) {
  m.def(
      "topology",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        const MeshView mesh = as_mesh_view(vertices, offsets, indices);
        Topology t = without_gil([&] { return topology(mesh); });
        py::dict d;
        d["vertices"] = t.vertices;
        d["edges"] = t.edges;
        d["faces"] = t.faces;
        d["euler_characteristic"] = t.euler_characteristic;
        d["components"] = t.components;
        d["edge_connected_components"] = t.edge_connected_components;
        d["boundary_edges"] = t.boundary_edges;
        d["boundary_loops"] = t.boundary_loops;
        d["non_manifold_edges"] = t.non_manifold_edges;
        d["non_manifold_vertices"] = t.non_manifold_vertices;
        d["unreferenced_vertices"] = t.unreferenced_vertices;
        d["is_closed"] = t.is_closed;
        d["is_edge_manifold"] = t.is_edge_manifold;
        d["is_vertex_manifold"] = t.is_vertex_manifold;
        d["is_oriented"] = t.is_oriented;
        d["genus"] = t.has_genus ? py::object(py::int_(t.genus)) : py::object(py::none());
        d["face_components"] = to_numpy(std::move(t.face_components));
        return d;
      },
      SHAPEQUERY_MESH_ARGS);
}

}  // namespace shapequery::bindings
