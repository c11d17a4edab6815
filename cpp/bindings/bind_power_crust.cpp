#include "common.hpp"
#include "shapequery/power_crust.hpp"

namespace shapequery::bindings {

void bind_power_crust(py::module_& m) {
  m.def(
      "power_crust",
      [](const CArray<double>& samples, const CArray<double>& centers, const CArray<double>& radii,
         const CArray<std::int64_t>& sample_poles,
         const std::optional<CArray<std::uint8_t>>& from_box,
         const std::optional<CArray<std::int8_t>>& labels, int threads, double deep_intersection,
         double box_margin, bool crust, bool merge_degenerate) {
        Snapshot snapshot;
        const PointsView s = as_points_view(snapshot, samples, "samples");
        const PointsView c = as_points_view(snapshot, centers, "centers");
        PolesView poles;
        poles.centers = c.data;
        poles.n_poles = c.n;
        poles.radii = vector_of(snapshot, radii, c.n, "radii", "pole").data;
        if (sample_poles.ndim() != 2 || sample_poles.shape(1) != 2 || sample_poles.shape(0) != s.n)
          throw InvalidInput("sample_poles must have shape (" + std::to_string(s.n) + ", 2)");
        poles.sample_poles = snapshot(sample_poles);
        poles.n_samples = s.n;
        if (from_box)
          poles.from_box = vector_of(snapshot, *from_box, c.n, "from_box", "pole").data;
        PowerCrustOptions options;
        options.threads = threads;
        options.deep_intersection = deep_intersection;
        options.box_margin = box_margin;
        options.crust = crust;
        options.merge_degenerate = merge_degenerate;
        if (!labels) return without_gil([&] { return power_crust(s, poles, options); });
        const LabelsView fixed = vector_of(snapshot, *labels, c.n, "labels", "pole");
        return without_gil([&] { return power_crust(s, poles, fixed, options); });
      },
      py::arg("samples").noconvert(), py::arg("centers").noconvert(), py::arg("radii").noconvert(),
      py::arg("sample_poles").noconvert(), py::arg("from_box").noconvert().none(true),
      py::arg("labels").noconvert().none(true), py::arg("threads"), py::arg("deep_intersection"),
      py::arg("box_margin"), py::arg("crust"), py::arg("merge_degenerate"));
}

}  // namespace shapequery::bindings
