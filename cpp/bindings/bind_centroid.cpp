#include "common.hpp"
#include "shapequery/centroid.hpp"

namespace shapequery::bindings {

void bind_centroid(py::module_& m) {
  py::enum_<CentroidMethod>(m, "CentroidMethod")
      .value("vertices", CentroidMethod::vertices)
      .value("surface", CentroidMethod::surface)
      .value("monte_carlo", CentroidMethod::monte_carlo)
      .value("volume", CentroidMethod::volume)
      .value("convex_decomposition", CentroidMethod::convex_decomposition);
  m.def(
      "centroid",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, CentroidMethod method, index_t samples,
         std::uint64_t seed, Closure closure) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return without_gil([&] { return centroid(mesh, {method, samples, seed, closure}); });
      },
      SHAPEQUERY_MESH_ARGS, py::arg("method"), py::arg("samples"), py::arg("seed"),
      py::arg("closure"));
}

}  // namespace shapequery::bindings
