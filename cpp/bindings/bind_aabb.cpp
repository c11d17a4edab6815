#include "common.hpp"
#include "shapequery/aabb.hpp"

namespace shapequery::bindings {

void bind_aabb(py::module_& m) {
  m.def(
      "aabb",
      [](const CArray<double>& points) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return aabb(view); });
      },
      py::arg("points").noconvert());
}

}  // namespace shapequery::bindings
