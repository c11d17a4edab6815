#include "common.hpp"
#include "shapequery/in_convex_hull.hpp"

namespace shapequery::bindings {

void bind_in_convex_hull(py::module_& m) {
  m.def(
      "in_convex_hull",
      [](const CArray<double>& vertices, const CArray<std::int64_t>& triangles,
         const CArray<double>& queries, double tolerance, bool exact) {
        Snapshot snapshot;
        const PointsView v = as_points_view(snapshot, vertices, "vertices");
        const PointsView q = as_points_view(snapshot, queries, "queries");
        if (triangles.ndim() != 2 || triangles.shape(1) != 3)
          throw InvalidInput("triangles must have shape (m, 3)");
        const MeshView hull =
            triangle_mesh_view(v.data, v.n, snapshot(triangles), triangles.shape(0));
        return to_numpy(without_gil([&] { return in_convex_hull(hull, q, {tolerance, exact}); }));
      },
      py::arg("vertices").noconvert(), py::arg("triangles").noconvert(),
      py::arg("queries").noconvert(), py::arg("tolerance"), py::arg("exact"));
}

}  // namespace shapequery::bindings
