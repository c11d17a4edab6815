#include "common.hpp"
#include "shapequery/topology.hpp"

namespace shapequery::bindings {

void bind_topology(py::module_& m) {
  m.def(
      "topology",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return without_gil([&] { return topology(mesh); });
      },
      SHAPEQUERY_MESH_ARGS);
}

}  // namespace shapequery::bindings
