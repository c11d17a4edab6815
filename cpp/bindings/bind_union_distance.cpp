#include "common.hpp"
#include "shapequery/union_distance.hpp"

namespace shapequery::bindings {

void bind_union_distance(py::module_& m) {
  m.def(
      "union_distance",
      [](const CArray<double>& centers, const CArray<double>& radii, const CArray<double>& points) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        const PointsView p = as_points_view(snapshot, points, "points");
        return to_numpy(without_gil([&] { return union_distance(balls, p); }));
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(), py::arg("points").noconvert());
  m.def(
      "union_boundary_distance",
      [](const CArray<double>& centers, const CArray<double>& radii, const CArray<double>& samples,
         std::int64_t per_ball, std::uint64_t seed) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        const PointsView s = as_points_view(snapshot, samples, "samples");
        return without_gil([&] { return union_boundary_distance(balls, s, {per_ball, seed}); });
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(),
      py::arg("samples").noconvert(), py::arg("per_ball"), py::arg("seed"));
}

}  // namespace shapequery::bindings
