#include "common.hpp"
#include "shapequery/poles.hpp"

namespace shapequery::bindings {

void bind_poles(py::module_& m) {
  m.def(
      "poles",
      [](const CArray<double>& points, int threads, double box_scale) {
        const PointsView view = as_points_view(points, "points");
        Poles p = without_gil([&] { return poles(view, {threads, box_scale}); });
        const auto n = static_cast<py::ssize_t>(p.n_samples);
        const auto k = static_cast<py::ssize_t>(p.n_poles());
        py::dict d;
        d["centers"] = to_numpy(std::move(p.centers), {k, 3});
        d["radii"] = to_numpy(std::move(p.radii));
        d["sample_poles"] = to_numpy(std::move(p.sample_poles), {n, 2});
        d["from_box"] = to_numpy(std::move(p.from_box));
        return d;
      },
      py::arg("points").noconvert(), py::arg("threads"), py::arg("box_scale"));
}

}  // namespace shapequery::bindings
