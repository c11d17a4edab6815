#include "common.hpp"
#include "shapequery/convex_decomposition.hpp"

namespace shapequery::bindings {

void bind_convex_decomposition(py::module_& m) {
  m.def(
      "convex_decomposition",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        // Nef polyhedra: a 72-face torus takes seconds, so every call can be interrupted
        expect_work(small_call_rows);
        return without_gil([&] { return convex_decomposition(mesh); });
      },
      SHAPEQUERY_MESH_ARGS);
}

}  // namespace shapequery::bindings
