#include "common.hpp"
#include "shapequery/vertex_normals.hpp"

namespace shapequery::bindings {

void bind_vertex_normals(py::module_& m) {
  py::enum_<NormalWeighting>(m, "NormalWeighting")
      .value("uniform", NormalWeighting::uniform)
      .value("area", NormalWeighting::area)
      .value("area_per_vertex", NormalWeighting::area_per_vertex)
      .value("angle", NormalWeighting::angle);
  m.def(
      "vertex_normals",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices, NormalWeighting weighting) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(without_gil([&] { return vertex_normals(mesh, {weighting}); }));
      },
      SHAPEQUERY_MESH_ARGS, py::arg("weighting"));
}

}  // namespace shapequery::bindings
