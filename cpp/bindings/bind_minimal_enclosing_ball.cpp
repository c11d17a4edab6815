#include "common.hpp"
#include "shapequery/minimal_enclosing_ball.hpp"

namespace shapequery::bindings {

void bind_minimal_enclosing_ball(py::module_& m) {
  m.def(
      "minimal_enclosing_ball",
      [](const CArray<double>& points) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return minimal_enclosing_ball(view); });
      },
      py::arg("points").noconvert());
  m.def(
      "minimal_enclosing_ball_of_balls",
      [](const CArray<double>& centers, const CArray<double>& radii) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        return without_gil([&] { return minimal_enclosing_ball(balls); });
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert());
}

}  // namespace shapequery::bindings
