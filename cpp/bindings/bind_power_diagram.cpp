#include "diagrams.hpp"
#include "shapequery/power_diagram.hpp"

namespace shapequery::bindings {

void bind_power_diagram(py::module_& m) {
  m.def(
      "power_diagram",
      [](const CArray<double>& points, const CArray<double>& weights, int threads,
         const std::optional<CArray<double>>& lo, const std::optional<CArray<double>>& hi,
         const std::optional<CArray<double>>& halfspaces) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2, 3});
        const WeightsView w = vector_of(snapshot, weights, view.n, "weights", "point");
        const VoronoiOptions options = voronoi_options(threads, lo, hi, halfspaces, view.dim);
        return without_gil([&] { return power_diagram(view, w, options); });
      },
      py::arg("points").noconvert(), py::arg("weights").noconvert(), py::arg("threads"),
      SHAPEQUERY_BOUNDS_ARGS);
}

}  // namespace shapequery::bindings
