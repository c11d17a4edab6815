#include "common.hpp"
#include "shapequery/convex_hull.hpp"

namespace shapequery::bindings {

void bind_convex_hull(py::module_& m) {
  py::enum_<HullMethod>(m, "HullMethod")
      .value("quickhull", HullMethod::quickhull)
      .value("delaunay", HullMethod::delaunay);
  m.def(
      "convex_hull",
      [](const CArray<double>& points, HullMethod method, bool merge_coplanar) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return convex_hull(view, {method, merge_coplanar}); });
      },
      py::arg("points").noconvert(), py::arg("method"), py::arg("merge_coplanar"));
}

}  // namespace shapequery::bindings
