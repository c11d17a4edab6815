#include "common.hpp"
#include "shapequery/union_distance.hpp"

namespace shapequery::bindings {

namespace {
const double* radii_of(const CArray<double>& radii, index_t n) {
  if (radii.ndim() != 1 || radii.shape(0) != n)
    throw InvalidInput("radii must have shape (" + std::to_string(n) + ",)");
  return radii.data();
}
}  // namespace

void bind_union_distance(py::module_& m) {
  m.def(
      "union_distance",
      [](const CArray<double>& centers, const CArray<double>& radii, const CArray<double>& points) {
        const PointsView c = as_points_view(centers, "centers");
        const double* r = radii_of(radii, c.n);
        const PointsView p = as_points_view(points, "points");
        std::vector<double> d = without_gil([&] { return union_distance(c, r, p); });
        return to_numpy(std::move(d));
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(), py::arg("points").noconvert());
  m.def(
      "union_boundary_distance",
      [](const CArray<double>& centers, const CArray<double>& radii, const CArray<double>& samples,
         std::int64_t per_ball, std::uint64_t seed) {
        const PointsView c = as_points_view(centers, "centers");
        const double* r = radii_of(radii, c.n);
        const PointsView s = as_points_view(samples, "samples");
        UnionBoundaryDistance u =
            without_gil([&] { return union_boundary_distance(c, r, s, {per_ball, seed}); });
        return py::make_tuple(u.max, u.mean, to_numpy(std::move(u.points)),
                              to_numpy(std::move(u.ball)), to_numpy(std::move(u.distances)));
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(),
      py::arg("samples").noconvert(), py::arg("per_ball"), py::arg("seed"));
}

}  // namespace shapequery::bindings
