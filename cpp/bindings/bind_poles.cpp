#include "common.hpp"
#include "shapequery/poles.hpp"

namespace shapequery::bindings {

void bind_poles(py::module_& m) {
  m.def(
      "poles",
      [](const CArray<double>& points, int threads, double box_scale) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return poles(view, {threads, box_scale}); });
      },
      py::arg("points").noconvert(), py::arg("threads"), py::arg("box_scale"));
}

}  // namespace shapequery::bindings
