#include "common.hpp"
#include "shapequery/dual_shape.hpp"

namespace shapequery::bindings {

void bind_dual_shape(py::module_& m) {
  m.def(
      "dual_shape",
      [](const CArray<double>& centers, const CArray<double>& radii) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        return without_gil([&] { return dual_shape(balls); });
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert());
}

}  // namespace shapequery::bindings
