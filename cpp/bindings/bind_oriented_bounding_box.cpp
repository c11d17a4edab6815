#include <algorithm>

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
        // the exact box solves pairs of hull edges, O(n^2) work: 64 points on a sphere
        // take 25 ms, 1,000 half a second, so from 64 points on the call is interruptible
        if (method == BoxMethod::exact)
          expect_work(std::min<index_t>(view.n, small_call_rows) * view.n);
        return without_gil([&] { return oriented_bounding_box(view, {method}); });
      },
      py::arg("points").noconvert(), py::arg("method"));
}

}  // namespace shapequery::bindings
