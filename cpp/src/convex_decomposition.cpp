#include "shapequery/convex_decomposition.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_decomposition_3.h>
#include <CGAL/convex_hull_3.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "detail/checks.hpp"
#include "detail/geometry.hpp"
#include "detail/kernel.hpp"
#include "detail/vertex_links.hpp"
#include "detail/winding_tree.hpp"
#include "shapequery/error.hpp"

namespace shapequery {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Nef = CGAL::Nef_polyhedron_3<Epeck>;
using ExactMesh = CGAL::Surface_mesh<Epeck::Point_3>;
using InexactMesh = CGAL::Surface_mesh<detail::Kernel::Point_3>;
using detail::Vec3;

/// Which input face a triangle of fan_triangles came from (polygons give several).
std::vector<index_t> triangle_sources(const MeshView& mesh) {
  std::vector<index_t> source;
  for (index_t f = 0; f < mesh.n_faces; ++f) {
    const index_t k = mesh.face_size(f);
    source.insert(source.end(), static_cast<std::size_t>(k == 3 ? 1 : k), f);
  }
  return source;
}

/// Closed, edge- and vertex-manifold and consistently oriented, or throws with the counts.
void require_manifold_solid(const MeshView& mesh) {
  const detail::VertexLinks links = detail::vertex_links(mesh, {/*fans=*/true});
  if (links.boundary_edges || links.non_manifold_edges || !links.is_oriented)
    throw NotClosed("convex_decomposition needs a closed, edge-manifold, consistently oriented "
                    "mesh; it has " + std::to_string(links.boundary_edges) + " boundary edges, " +
                    std::to_string(links.non_manifold_edges) + " non-manifold edges" +
                    (links.is_oriented ? "" : " and inconsistently oriented faces"));
  for (index_t v = 0; v < mesh.n_vertices; ++v)
    if (links.fans[v] > 1)
      throw InvalidInput("convex_decomposition needs a vertex-manifold mesh; vertex " +
                         std::to_string(v) + " joins " + std::to_string(links.fans[v]) +
                         " cones of faces that share only the vertex");
}

struct FirstIntersection {};

/// Throws InvalidInput for the first degenerate triangle or intersecting pair,
/// naming the input faces; CGAL's Nef construction assumes neither.
void require_embedded(const detail::Triangles& t, const std::vector<index_t>& source,
                      index_t n_points) {
  using Point = detail::Kernel::Point_3;
  InexactMesh sm;
  std::vector<InexactMesh::Vertex_index> vertex(static_cast<std::size_t>(n_points));
  for (index_t v = 0; v < n_points; ++v)
    vertex[v] = sm.add_vertex(Point(t.vertices[3 * v], t.vertices[3 * v + 1], t.vertices[3 * v + 2]));
  for (index_t f = 0; f < t.count; ++f) {
    const index_t* tri = t.indices + 3 * f;
    if (CGAL::collinear(sm.point(vertex[tri[0]]), sm.point(vertex[tri[1]]), sm.point(vertex[tri[2]])))
      throw InvalidInput("convex_decomposition needs non-degenerate faces; faces[" +
                         std::to_string(source[f]) + "] has zero area (collinear or repeated " +
                         "vertices)");
    if (sm.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]) == InexactMesh::null_face())
      throw InvalidInput("convex_decomposition: faces[" + std::to_string(source[f]) +
                         "] cannot join a manifold surface");
  }
  std::pair<index_t, index_t> pair{-1, -1};
  try {
    CGAL::Polygon_mesh_processing::self_intersections(
        sm, boost::make_function_output_iterator([&](const auto& faces) {
          pair = {source[faces.first.idx()], source[faces.second.idx()]};
          throw FirstIntersection{};
        }));
  } catch (const FirstIntersection&) {
  }
  if (pair.first >= 0)
    throw InvalidInput("convex_decomposition needs a surface without self-intersections; faces[" +
                       std::to_string(pair.first) + "] and faces[" + std::to_string(pair.second) +
                       "] intersect (or touch away from their shared vertices)");
}

double signed_volume(const detail::Triangles& t) {
  const Vec3 o = detail::position(t.vertices, t.indices[0]);
  double six = 0;
  for (index_t f = 0; f < t.count; ++f) {
    const index_t* tri = t.indices + 3 * f;
    six += detail::dot(detail::position(t.vertices, tri[0]) - o,
                       detail::cross(detail::position(t.vertices, tri[1]) - o,
                                     detail::position(t.vertices, tri[2]) - o));
  }
  return six / 6;
}

/// Appends one convex piece (the exact hull of a Nef volume's vertices) and its centres.
void add_piece(ConvexDecomposition& out, const std::vector<Epeck::Point_3>& points,
               const Vec3& origin, Vec3& weighted_center, Vec3& weighted_surface_center) {
  ExactMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  if (hull.number_of_faces() < 4) return;  // a flat shell bounds no volume
  const index_t first = out.vertices.rows;
  for (const auto v : hull.vertices()) {
    const auto& p = hull.point(v);
    out.vertices.push_row({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  // Integrals about the piece's first vertex: the piece is small, the sums stay accurate.
  const Vec3 a = detail::position(out.vertices.data.data(), first);
  double six_volume = 0, area = 0;
  Vec3 moment, surface_moment;
  for (const auto f : hull.faces()) {
    index_t tri[3];
    int i = 0;
    for (const auto v : hull.vertices_around_face(hull.halfedge(f))) tri[i++] = first + v.idx();
    out.triangles.push_row({tri[0], tri[1], tri[2]});
    const Vec3 p = detail::position(out.vertices.data.data(), tri[0]) - a;
    const Vec3 q = detail::position(out.vertices.data.data(), tri[1]) - a;
    const Vec3 r = detail::position(out.vertices.data.data(), tri[2]) - a;
    const double six = detail::dot(p, detail::cross(q, r));  // the tetrahedron (a, p, q, r)
    six_volume += six;
    moment += (six / 4) * (p + q + r);  // its centroid relative to a is (p + q + r) / 4
    const double twice_area = detail::norm(detail::cross(q - p, r - p));
    area += twice_area / 2;
    surface_moment += (twice_area / 6) * (p + q + r);
  }
  const double volume = six_volume / 6;
  const Vec3 center = a + (1 / six_volume) * moment;
  const Vec3 surface_center = a + (1 / area) * surface_moment;
  out.volumes.push_back(volume);
  out.centers.push_row({center.x, center.y, center.z});
  out.surface_centers.push_row({surface_center.x, surface_center.y, surface_center.z});
  out.vertex_offsets.push_back(out.vertices.rows);
  out.triangle_offsets.push_back(out.triangles.rows);
  out.volume += volume;
  weighted_center += volume * (center - origin);
  weighted_surface_center += volume * (surface_center - origin);
}

}  // namespace

ConvexDecomposition convex_decomposition(const MeshView& mesh) {
  detail::check_mesh_layout(mesh);
  if (mesh.n_faces == 0) throw DegenerateInput("convex_decomposition of a mesh with no faces");
  require_manifold_solid(mesh);  // also checks every index
  const detail::Triangles t = detail::fan_triangles(mesh);
  const index_t n_points = mesh.is_triangle_mesh()
                               ? mesh.n_vertices
                               : static_cast<index_t>(t.own_vertices.size() / 3);
  require_embedded(t, triangle_sources(mesh), n_points);
  const double enclosed = signed_volume(t);
  const bool inward = enclosed < 0;

  // The exact Nef polyhedron of the surface (doubles are exact rationals), turned outward.
  ExactMesh exact;
  std::vector<ExactMesh::Vertex_index> vertex(static_cast<std::size_t>(n_points));
  for (index_t v = 0; v < n_points; ++v)
    vertex[v] = exact.add_vertex(
        Epeck::Point_3(t.vertices[3 * v], t.vertices[3 * v + 1], t.vertices[3 * v + 2]));
  for (index_t f = 0; f < t.count; ++f) {
    const index_t* tri = t.indices + 3 * f;
    exact.add_face(vertex[tri[0]], vertex[inward ? tri[2] : tri[1]], vertex[inward ? tri[1] : tri[2]]);
  }
  for (index_t v = 0; v < n_points; ++v)
    if (exact.is_isolated(vertex[v])) exact.remove_vertex(vertex[v]);  // unused by any face
  exact.collect_garbage();
  Nef nef(exact);
  exact.clear();
  CGAL::convex_decomposition_3(nef);

  ConvexDecomposition out;
  const Vec3 origin = detail::position(t.vertices, t.indices[0]);
  Vec3 weighted_center, weighted_surface_center;
  std::vector<Epeck::Point_3> points;
  for (auto c = ++nef.volumes_begin(); c != nef.volumes_end(); ++c) {  // the first is outside
    if (!c->mark()) continue;  // a cavity
    CGAL::Polyhedron_3<Epeck> shell;
    nef.convert_inner_shell_to_polyhedron(c->shells_begin(), shell);
    points.assign(shell.points_begin(), shell.points_end());
    add_piece(out, points, origin, weighted_center, weighted_surface_center);
  }
  if (!(out.volume > 0)) throw DegenerateInput("convex_decomposition: the mesh encloses no volume");
  // Components wound against each other (not a cavity inside its shell) make
  // Nef's solid differ from the enclosed volume; the pieces would then be wrong.
  if (!(std::abs(out.volume - std::abs(enclosed)) <= 1e-9 * std::abs(enclosed)))
    throw InvalidInput("convex_decomposition: the pieces' volume " + std::to_string(out.volume) +
                       " differs from the enclosed volume " + std::to_string(std::abs(enclosed)) +
                       ": the mesh's components are oriented inconsistently with each other");
  const Vec3 center = origin + (1 / out.volume) * weighted_center;
  const Vec3 surface_center = origin + (1 / out.volume) * weighted_surface_center;
  out.center = {center.x, center.y, center.z};
  out.surface_center = {surface_center.x, surface_center.y, surface_center.z};
  return out;
}

}  // namespace shapequery
