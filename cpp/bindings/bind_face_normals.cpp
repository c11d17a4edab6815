#include "common.hpp"
#include "shapequery/face_normals.hpp"

namespace shapequery::bindings {

void bind_face_normals(py::module_& m) {
  m.def(
      "face_normals",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(without_gil([&] { return face_normals(mesh); }));
      },
      SHAPEQUERY_MESH_ARGS);
  m.def(
      "face_areas",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        return to_numpy(without_gil([&] { return face_areas(mesh); }));
      },
      SHAPEQUERY_MESH_ARGS);
}

}  // namespace shapequery::bindings
