#include "common.hpp"
#include "shapequery/mass_properties.hpp"

namespace shapequery::bindings {

void bind_mass_properties(py::module_& m) {
  py::enum_<Closure>(m, "Closure")
      .value("manifold", Closure::manifold)
      .value("cycle", Closure::cycle)
      .value("none", Closure::none);
  m.def(
      "mass_properties",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, double density, Closure closure,
         bool per_component) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return without_gil(
            [&] { return mass_properties(mesh, {density, closure, per_component}); });
      },
      SHAPEQUERY_MESH_ARGS, py::arg("density"), py::arg("closure"), py::arg("per_component"));
}

}  // namespace shapequery::bindings
