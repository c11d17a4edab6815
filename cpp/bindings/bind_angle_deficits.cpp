#include "common.hpp"
#include "shapequery/angle_deficits.hpp"

namespace shapequery::bindings {

void bind_angle_deficits(py::module_& m) {
  py::enum_<BoundaryRule>(m, "BoundaryRule")
      .value("gauss_bonnet", BoundaryRule::gauss_bonnet)
      .value("ignore", BoundaryRule::ignore);
  m.def(
      "angle_deficits",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, BoundaryRule boundary) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(without_gil([&] { return angle_deficits(mesh, {boundary}); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("boundary"));
}

}  // namespace shapequery::bindings
