#include "diagrams.hpp"
#include "shapequery/voronoi.hpp"

namespace shapequery::bindings {

void bind_voronoi(py::module_& m) {
  m.def(
      "voronoi",
      [](const CArray<double>& points, int threads, const std::optional<CArray<double>>& lo,
         const std::optional<CArray<double>>& hi,
         const std::optional<CArray<double>>& halfspaces) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2, 3});
        const VoronoiOptions options = voronoi_options(threads, lo, hi, halfspaces, view.dim);
        return without_gil([&] { return voronoi(view, options); });
      },
      py::arg("points").noconvert(), py::arg("threads"), SHAPEQUERY_BOUNDS_ARGS);
}

}  // namespace shapequery::bindings
