#include "common.hpp"
#include "shapequery/bounding_cylinder.hpp"

namespace shapequery::bindings {

void bind_bounding_cylinder(py::module_& m) {
  m.def(
      "bounding_cylinder",
      [](const CArray<double>& points, std::optional<std::array<double, 3>> axis) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        BoundingCylinderOptions options;
        if (axis) options.has_axis = true, options.axis = *axis;
        return without_gil([&] { return bounding_cylinder(view, options); });
      },
      py::arg("points").noconvert(), py::arg("axis").none(true));
}

}  // namespace shapequery::bindings
