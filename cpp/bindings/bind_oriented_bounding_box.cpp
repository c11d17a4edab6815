#include "common.hpp"
#include "shapequery/oriented_bounding_box.hpp"

namespace shapequery::bindings {

void bind_oriented_bounding_box(py::module_& m) {
  py::enum_<BoxMethod>(m, "BoxMethod")
      .value("pca", BoxMethod::pca)
      .value("fast", BoxMethod::fast)
      .value("search", BoxMethod::search)
      .value("exact", BoxMethod::exact);
  m.def(
      "oriented_bounding_box",
      [](const CArray<double>& points, BoxMethod method) {
        Snapshot snapshot;
        const PointsView view = as_points_view(snapshot, points, "points");
        return without_gil([&] { return oriented_bounding_box(view, {method}); });
      },
      py::arg("points").noconvert(), py::arg("method"));
}

}  // namespace shapequery::bindings
