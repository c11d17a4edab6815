#include "common.hpp"
#include "shapequery/contains.hpp"

namespace shapequery::bindings {

void bind_contains(py::module_& m) {
  py::enum_<InsideMethod>(m, "InsideMethod")
      .value("automatic", InsideMethod::automatic)
      .value("parity", InsideMethod::parity)
      .value("winding_number", InsideMethod::winding_number);
  m.def(
      "contains",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, const CArray<double>& points, InsideMethod method,
         double beta) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        const PointsView view = as_points_view(snapshot, points, "points");
        // uint8 0/1; the Python layer views it as bool without a copy
        return to_numpy(without_gil([&] { return contains(mesh, view, {method, beta}); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("points").noconvert(), py::arg("method"), py::arg("beta"));
}

}  // namespace shapequery::bindings
