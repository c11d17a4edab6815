// The extension module shapequery._core: one bind_<query> call per query.
#include <pybind11/pybind11.h>

#include "common.hpp"

namespace py = pybind11;

namespace shapequery::bindings {
void bind_records(py::module_& m);
void bind_mesh(py::module_& m);
void bind_face_normals(py::module_& m);
void bind_vertex_normals(py::module_& m);
void bind_angle_deficits(py::module_& m);
void bind_gaussian_curvature(py::module_& m);
void bind_topology(py::module_& m);
void bind_mass_properties(py::module_& m);
void bind_contains(py::module_& m);
void bind_centroid(py::module_& m);
void bind_convex_decomposition(py::module_& m);
void bind_winding_number(py::module_& m);
void bind_convex_hull(py::module_& m);
void bind_in_convex_hull(py::module_& m);
void bind_aabb(py::module_& m);
void bind_bounding_sphere(py::module_& m);
void bind_minimal_enclosing_ball(py::module_& m);
void bind_minimal_enclosing_circle(py::module_& m);
void bind_oriented_bounding_box(py::module_& m);
void bind_bounding_cylinder(py::module_& m);
void bind_delaunay(py::module_& m);
void bind_regular_triangulation(py::module_& m);
void bind_voronoi(py::module_& m);
void bind_power_diagram(py::module_& m);
void bind_sample_surface(py::module_& m);
void bind_power_crust(py::module_& m);
void bind_poles(py::module_& m);
void bind_union_volume(py::module_& m);
void bind_union_distance(py::module_& m);
void bind_dual_shape(py::module_& m);
void bind_union_medial_axis(py::module_& m);
}  // namespace shapequery::bindings

PYBIND11_MODULE(_core, m, py::mod_gil_not_used()) {
  m.doc() = "shapequery's private C++ core; use the shapequery package instead.";
  m.attr("__version__") = SHAPEQUERY_VERSION;
  using namespace shapequery::bindings;
  main_thread_ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  bind_records(m);  // first: the signatures below name the record classes
  bind_mesh(m);
  bind_face_normals(m);
  bind_vertex_normals(m);
  bind_angle_deficits(m);
  bind_gaussian_curvature(m);
  bind_topology(m);
  bind_mass_properties(m);
  bind_contains(m);
  bind_centroid(m);
  bind_convex_decomposition(m);
  bind_winding_number(m);
  bind_convex_hull(m);
  bind_in_convex_hull(m);
  bind_aabb(m);
  bind_bounding_sphere(m);
  bind_minimal_enclosing_ball(m);
  bind_minimal_enclosing_circle(m);
  bind_oriented_bounding_box(m);
  bind_bounding_cylinder(m);
  bind_delaunay(m);
  bind_regular_triangulation(m);
  bind_voronoi(m);
  bind_power_diagram(m);
  bind_sample_surface(m);
  bind_power_crust(m);
  bind_poles(m);
  bind_union_volume(m);
  bind_union_distance(m);
  bind_dual_shape(m);
  bind_union_medial_axis(m);
}
