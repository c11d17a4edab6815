#include "common.hpp"
#include "shapequery/gaussian_curvature.hpp"

namespace shapequery::bindings {

void bind_gaussian_curvature(py::module_& m) {
  py::enum_<VertexArea>(m, "VertexArea")
      .value("barycentric", VertexArea::barycentric)
      .value("voronoi", VertexArea::voronoi);
  m.def(
      "gaussian_curvature",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, VertexArea area, BoundaryRule boundary) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(
            without_gil([&] { return gaussian_curvature(mesh, {area, boundary}); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("area"), py::arg("boundary"));
  m.def(
      "vertex_areas",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, VertexArea area) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(without_gil([&] { return vertex_areas(mesh, area); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("area"));
}

}  // namespace shapequery::bindings
