#include "common.hpp"
#include "shapequery/minimal_enclosing_circle.hpp"

namespace shapequery::bindings {

void bind_minimal_enclosing_circle(py::module_& m) {
  m.def(
      "minimal_enclosing_circle",
      [](const CArray<double>& points) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2});
        return without_gil([&] { return minimal_enclosing_circle(view); });
      },
      py::arg("points").noconvert());
}

}  // namespace shapequery::bindings
