#include "common.hpp"
#include "shapequery/union_volume.hpp"

namespace shapequery::bindings {

void bind_union_volume(py::module_& m) {
  m.def(
      "union_volume",
      [](const CArray<double>& centers, const CArray<double>& radii, int method,
         std::int64_t samples, std::uint64_t seed, int threads) {
        const PointsView view = as_points_view(centers, "centers");
        if (radii.ndim() != 1 || radii.shape(0) != view.n)
          throw InvalidInput("radii must have shape (" + std::to_string(view.n) + ",)");
        const double* r = radii.data();
        UnionVolumeOptions options;
        options.method = static_cast<UnionVolumeMethod>(method);
        options.samples = samples;
        options.seed = seed;
        options.threads = threads;
        UnionVolume u = without_gil([&] { return union_volume(view, r, options); });
        return py::make_tuple(u.volume, u.standard_error, to_numpy(std::move(u.ball_volumes)));
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(), py::arg("method"),
      py::arg("samples"), py::arg("seed"), py::arg("threads"));
}

}  // namespace shapequery::bindings
