// The result records as Python classes: one converter per C++ record. Every
// field is read-only; array fields are numpy views of the record's storage
// (zero copy: the record moves into the Python object a query returns).
#include <pybind11/typing.h>

#include "common.hpp"
#include "shapequery/aabb.hpp"
#include "shapequery/bounding_cylinder.hpp"
#include "shapequery/centroid.hpp"
#include "shapequery/convex_decomposition.hpp"
#include "shapequery/convex_hull.hpp"
#include "shapequery/mass_properties.hpp"
#include "shapequery/minimal_enclosing_ball.hpp"
#include "shapequery/minimal_enclosing_circle.hpp"
#include "shapequery/oriented_bounding_box.hpp"
#include "shapequery/poles.hpp"
#include "shapequery/power_crust.hpp"
#include "shapequery/sample_surface.hpp"
#include "shapequery/simplicial_complex.hpp"
#include "shapequery/topology.hpp"
#include "shapequery/union_distance.hpp"
#include "shapequery/union_medial_axis.hpp"
#include "shapequery/union_volume.hpp"
#include "shapequery/voronoi.hpp"

namespace shapequery::bindings {

void bind_records(py::module_& m) {
  RecordClass<AxisAlignedBox>(m, "AxisAlignedBox")
      .array("lower", &AxisAlignedBox::lower)
      .array("upper", &AxisAlignedBox::upper);
  RecordClass<Ball>(m, "Ball")
      .array("center", &Ball::center)
      .value("radius", &Ball::radius)
      .vector("support", &Ball::support);
  RecordClass<Circle>(m, "Circle")
      .array("center", &Circle::center)
      .value("radius", &Circle::radius)
      .vector("support", &Circle::support);
  RecordClass<OrientedBox>(m, "OrientedBox")
      .array("center", &OrientedBox::center)
      .array("axes", &OrientedBox::axes, {3, 3})
      .array("extents", &OrientedBox::extents)
      .value("volume", &OrientedBox::volume);
  RecordClass<Cylinder>(m, "Cylinder")
      .array("center", &Cylinder::center)
      .array("axis", &Cylinder::axis)
      .value("radius", &Cylinder::radius)
      .value("height", &Cylinder::height);
  RecordClass<ConvexHull>(m, "ConvexHull")
      .matrix("vertices", &ConvexHull::vertices)
      .vector("vertex_indices", &ConvexHull::vertex_indices)
      .matrix("triangles", &ConvexHull::triangles)
      .vector("offsets", &ConvexHull::offsets)
      .vector("indices", &ConvexHull::indices)
      .value("volume", &ConvexHull::volume)
      .value("area", &ConvexHull::area);

  RecordClass<MassProperties>(m, "MassProperties")
      .value("volume", &MassProperties::volume)
      .value("mass", &MassProperties::mass)
      .value("area", &MassProperties::area)
      .array("center_of_mass", &MassProperties::center_of_mass)
      .array("inertia", &MassProperties::inertia, {3, 3})
      .array("surface_centroid", &MassProperties::surface_centroid)
      .value("inverted", &MassProperties::inverted)
      .value("is_solid", &MassProperties::is_solid);
  RecordClass<MassPropertiesResult>(m, "MassPropertiesResult")
      .value("total", &MassPropertiesResult::total)
      .value("boundary_edges", &MassPropertiesResult::boundary_edges)
      .value("non_manifold_edges", &MassPropertiesResult::non_manifold_edges)
      .property("components", [](const py::object& self) {
        py::list out;
        for (const MassProperties& c : self.cast<const MassPropertiesResult&>().components)
          out.append(py::cast(&c, py::return_value_policy::reference_internal, self));
        return py::reinterpret_steal<py::typing::List<MassProperties>>(out.release());
      });
  RecordClass<Centroid>(m, "Centroid")
      .array("point", &Centroid::point)
      .array("standard_error", &Centroid::standard_error)
      .value("samples", &Centroid::samples)
      .value("inside", &Centroid::inside);
  RecordClass<ConvexDecomposition>(m, "ConvexDecomposition")
      .matrix("vertices", &ConvexDecomposition::vertices)
      .matrix("triangles", &ConvexDecomposition::triangles)
      .vector("vertex_offsets", &ConvexDecomposition::vertex_offsets)
      .vector("triangle_offsets", &ConvexDecomposition::triangle_offsets)
      .vector("volumes", &ConvexDecomposition::volumes)
      .matrix("centers", &ConvexDecomposition::centers)
      .matrix("surface_centers", &ConvexDecomposition::surface_centers)
      .array("center", &ConvexDecomposition::center)
      .array("surface_center", &ConvexDecomposition::surface_center)
      .value("volume", &ConvexDecomposition::volume)
      .value("slivers", &ConvexDecomposition::slivers);
  RecordClass<Topology>(m, "Topology")
      .value("vertices", &Topology::vertices)
      .value("edges", &Topology::edges)
      .value("faces", &Topology::faces)
      .value("euler_characteristic", &Topology::euler_characteristic)
      .value("components", &Topology::components)
      .value("edge_connected_components", &Topology::edge_connected_components)
      .value("boundary_edges", &Topology::boundary_edges)
      .value("boundary_loops", &Topology::boundary_loops)
      .value("non_manifold_edges", &Topology::non_manifold_edges)
      .value("non_manifold_vertices", &Topology::non_manifold_vertices)
      .value("unreferenced_vertices", &Topology::unreferenced_vertices)
      .value("is_closed", &Topology::is_closed)
      .value("is_edge_manifold", &Topology::is_edge_manifold)
      .value("is_vertex_manifold", &Topology::is_vertex_manifold)
      .value("is_oriented", &Topology::is_oriented)
      .property("genus",  // has_genus and genus, as one optional
                             [](const Topology& t) -> std::optional<index_t> {
                               if (!t.has_genus) return std::nullopt;
                               return t.genus;
                             })
      .vector("face_components", &Topology::face_components);
  RecordClass<SurfaceSamples>(m, "SurfaceSamples")
      .matrix("points", &SurfaceSamples::points)
      .vector("face_index", &SurfaceSamples::face_index);

  const auto simplex_size = [](const Triangulation& t) { return t.dim + 1; };
  RecordClass<Triangulation>(m, "Triangulation")
      .value("dim", &Triangulation::dim)
      .value("n_points", &Triangulation::n_points)
      .value("n_vertices", &Triangulation::n_vertices)
      .table("simplices", &Triangulation::simplices, simplex_size)
      .table("neighbors", &Triangulation::neighbors, simplex_size)
      .table("hull_facets", &Triangulation::hull_facets, [](const Triangulation& t) { return t.dim; })
      .vector("vertex_map", &Triangulation::vertex_map);
  // The cells do not store their dimension: it is that of their centroids (n >= 1 rows).
  const auto cell_dim = [](const ClippedCells& c) {
    return c.volumes.empty() ? 0 : c.centroids.size() / c.volumes.size();
  };
  RecordClass<ClippedCells>(m, "ClippedCells")
      .vector("volumes", &ClippedCells::volumes)
      .table("centroids", &ClippedCells::centroids, cell_dim)
      .table("vertices", &ClippedCells::vertices, cell_dim)
      .vector("vertex_offsets", &ClippedCells::vertex_offsets)
      .vector("face_offsets", &ClippedCells::face_offsets)
      .vector("face_vertices", &ClippedCells::face_vertices)
      .vector("face_neighbors", &ClippedCells::face_neighbors)
      .vector("cell_face_offsets", &ClippedCells::cell_face_offsets);
  RecordClass<PowerDiagram>(m, "PowerDiagram")
      .value("triangulation", &PowerDiagram::triangulation)
      .table("vertices", &PowerDiagram::vertices,
             [](const PowerDiagram& p) { return p.triangulation.dim; })
      .vector("cell_offsets", &PowerDiagram::cell_offsets)
      .vector("cell_vertices", &PowerDiagram::cell_vertices)
      .vector("cell_unbounded", &PowerDiagram::cell_unbounded)
      .matrix("ridge_points", &PowerDiagram::ridge_points)
      .vector("ridge_offsets", &PowerDiagram::ridge_offsets)
      .vector("ridge_vertices", &PowerDiagram::ridge_vertices)
      .property("cells", [](const py::object& self) {  // None unless clipped
        const PowerDiagram& p = self.cast<const PowerDiagram&>();
        py::object out = py::none();
        if (p.clipped) out = py::cast(&p.cells, py::return_value_policy::reference_internal, self);
        return py::reinterpret_steal<py::typing::Optional<ClippedCells>>(out.release());
      });

  RecordClass<SimplicialComplex>(m, "SimplicialComplex")
      .vector("vertices", &SimplicialComplex::vertices)
      .matrix("edges", &SimplicialComplex::edges)
      .matrix("triangles", &SimplicialComplex::triangles)
      .matrix("tetrahedra", &SimplicialComplex::tetrahedra);
  RecordClass<Poles>(m, "Poles")
      .value("n_samples", &Poles::n_samples)
      .matrix("centers", &Poles::centers)
      .vector("radii", &Poles::radii)
      .matrix("sample_poles", &Poles::sample_poles)
      .vector("from_box", &Poles::from_box);
  RecordClass<PowerCrust>(m, "PowerCrust")
      .vector("labels", &PowerCrust::labels)
      .vector("confidence", &PowerCrust::confidence)
      .value("n_unlabeled", &PowerCrust::n_unlabeled)
      .matrix("vertices", &PowerCrust::vertices)
      .vector("face_offsets", &PowerCrust::face_offsets)
      .vector("face_indices", &PowerCrust::face_indices)
      .matrix("face_poles", &PowerCrust::face_poles)
      .value("n_open_faces", &PowerCrust::n_open_faces)
      .value("power_shape", &PowerCrust::power_shape);
  RecordClass<UnionVolume>(m, "UnionVolume")
      .value("volume", &UnionVolume::volume)
      .value("standard_error", &UnionVolume::standard_error)
      .vector("ball_volumes", &UnionVolume::ball_volumes);
  RecordClass<UnionBoundaryDistance>(m, "UnionBoundaryDistance")
      .value("max", &UnionBoundaryDistance::max)
      .value("mean", &UnionBoundaryDistance::mean)
      .matrix("points", &UnionBoundaryDistance::points)
      .vector("ball", &UnionBoundaryDistance::ball)
      .vector("distances", &UnionBoundaryDistance::distances);
  RecordClass<UnionMedialAxis>(m, "UnionMedialAxis")
      .matrix("points", &UnionMedialAxis::points)
      .vector("radii", &UnionMedialAxis::radii)
      .vector("vertices", &UnionMedialAxis::vertices)
      .matrix("edges", &UnionMedialAxis::edges)
      .matrix("triangles", &UnionMedialAxis::triangles)
      .vector("polygon_offsets", &UnionMedialAxis::polygon_offsets)
      .vector("polygon_indices", &UnionMedialAxis::polygon_indices)
      .value("n_sides", &UnionMedialAxis::n_sides);
}

}  // namespace shapequery::bindings
