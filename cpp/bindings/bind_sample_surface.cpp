#include "common.hpp"
#include "shapequery/sample_surface.hpp"

namespace shapequery::bindings {

void bind_sample_surface(py::module_& m) {
  m.def(
      "sample_surface",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, index_t count, std::uint64_t seed) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        expect_work(count);
        return without_gil([&] { return sample_surface(mesh, count, {seed}); });
      },
      SHAPEQUERY_MESH_ARGS, py::arg("count"), py::arg("seed"));
}

}  // namespace shapequery::bindings
