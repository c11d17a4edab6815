#include "common.hpp"
#include "shapequery/winding_number.hpp"

namespace shapequery::bindings {

void bind_winding_number(py::module_& m) {
  m.def(
      "winding_number",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, const CArray<double>& points, double beta) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        const PointsView view = as_points_view(snapshot, points, "points");
        return to_numpy(without_gil([&] { return winding_number(mesh, view, {beta}); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("points").noconvert(), py::arg("beta"));
}

}  // namespace shapequery::bindings
