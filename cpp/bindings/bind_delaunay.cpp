#include "common.hpp"
#include "shapequery/delaunay.hpp"

namespace shapequery::bindings {

void bind_delaunay(py::module_& m) {
  m.def(
      "delaunay",
      [](const CArray<double>& points, int threads) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2, 3});
        return without_gil([&] { return delaunay(view, {threads}); });
      },
      py::arg("points").noconvert(), py::arg("threads"));
  m.def(
      "locate",
      [](const CArray<double>& points, const CArray<std::int64_t>& simplices,
         const CArray<std::int64_t>& neighbors, const CArray<double>& queries) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points", {2, 3});
        const PointsView q = as_points_view(snapshot, queries, "queries", {view.dim});
        const auto k = static_cast<py::ssize_t>(view.dim + 1);
        if (simplices.ndim() != 2 || simplices.shape(1) != k)
          throw InvalidInput("simplices must have shape (t, " + std::to_string(k) + ")");
        if (neighbors.ndim() != 2 || neighbors.shape(0) != simplices.shape(0) ||
            neighbors.shape(1) != k)
          throw InvalidInput("neighbors must have the shape of simplices");
        const TriangulationView t{snapshot(simplices), snapshot(neighbors), simplices.shape(0),
                                  view.dim};
        return to_numpy(without_gil([&] { return locate(view, t, q); }));
      },
      py::arg("points").noconvert(), py::arg("simplices").noconvert(),
      py::arg("neighbors").noconvert(), py::arg("queries").noconvert());
}

}  // namespace shapequery::bindings
