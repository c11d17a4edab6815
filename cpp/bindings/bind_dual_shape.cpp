#include "common.hpp"
#include "shapequery/dual_shape.hpp"

namespace shapequery::bindings {

void bind_dual_shape(py::module_& m) {
  m.def(
      "dual_shape",
      [](const CArray<double>& centers, const CArray<double>& radii) {
        const PointsView view = as_points_view(centers, "centers");
        if (radii.ndim() != 1 || radii.shape(0) != view.n)
          throw InvalidInput("radii must have shape (" + std::to_string(view.n) + ",)");
        const double* r = radii.data();
        SimplicialComplex k = without_gil([&] { return dual_shape(view, r); });
        const auto ne = static_cast<py::ssize_t>(k.n_edges());
        const auto nf = static_cast<py::ssize_t>(k.n_triangles());
        const auto nt = static_cast<py::ssize_t>(k.n_tetrahedra());
        return py::make_tuple(to_numpy(std::move(k.vertices)), to_numpy(std::move(k.edges), {ne, 2}),
                              to_numpy(std::move(k.triangles), {nf, 3}),
                              to_numpy(std::move(k.tetrahedra), {nt, 4}));
      },
      py::arg("centers").noconvert(), py::arg("radii").noconvert());
}

}  // namespace shapequery::bindings
