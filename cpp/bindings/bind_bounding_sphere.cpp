#include "common.hpp"
#include "shapequery/bounding_sphere.hpp"

namespace shapequery::bindings {

void bind_bounding_sphere(py::module_& m) {
  py::enum_<SphereMethod>(m, "SphereMethod")
      .value("centroid", SphereMethod::centroid)
      .value("ritter", SphereMethod::ritter);
  m.def(
      "bounding_sphere",
      [](const CArray<double>& points, SphereMethod method) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return bounding_sphere(view, {method}); });
      },
      py::arg("points").noconvert(), py::arg("method"));
}

}  // namespace shapequery::bindings
