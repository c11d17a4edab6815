#include "common.hpp"
#include "shapequery/union_medial_axis.hpp"

namespace shapequery::bindings {

void bind_union_medial_axis(py::module_& m) {
  m.def(
      "union_medial_axis",
      [](const CArray<double>& centers, const CArray<double>& radii) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        return without_gil([&] { return union_medial_axis(balls); });
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert());
}

}  // namespace shapequery::bindings
