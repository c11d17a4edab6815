#include "common.hpp"
#include "shapequery/union_volume.hpp"

namespace shapequery::bindings {

void bind_union_volume(py::module_& m) {
  py::enum_<UnionVolumeMethod>(m, "UnionVolumeMethod")
      .value("exact", UnionVolumeMethod::exact)
      .value("monte_carlo", UnionVolumeMethod::monte_carlo);
  m.def(
      "union_volume",
      [](const CArray<double>& centers, const CArray<double>& radii, UnionVolumeMethod method,
         std::int64_t samples, std::uint64_t seed, int threads) {
        Snapshot snapshot;
        const BallsView balls = as_balls_view(snapshot, centers, radii);
        if (method == UnionVolumeMethod::monte_carlo) expect_work(samples);
        return without_gil(
            [&] { return union_volume(balls, {method, samples, seed, threads}); });
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert(), py::arg("method"),
      py::arg("samples"), py::arg("seed"), py::arg("threads"));
}

}  // namespace shapequery::bindings
