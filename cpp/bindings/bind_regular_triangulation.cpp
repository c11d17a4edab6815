#include "common.hpp"
#include "shapequery/regular_triangulation.hpp"

namespace shapequery::bindings {

void bind_regular_triangulation(py::module_& m) {
  m.def(
      "regular_triangulation",
      [](const CArray<double>& points, const CArray<double>& weights, int threads) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2, 3});
        const WeightsView w = vector_of(snapshot, weights, view.n, "weights", "point");
        return without_gil([&] { return regular_triangulation(view, w, {threads}); });
      },
      py::arg("points").noconvert(), py::arg("weights").noconvert(), py::arg("threads"));
}

}  // namespace shapequery::bindings
