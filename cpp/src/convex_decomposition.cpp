#include "shapequery/convex_decomposition.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "detail/cancel.hpp"
#include "detail/checks.hpp"
#include "detail/convex_decomposition_3.hpp"
#include "detail/disjoint_sets.hpp"
#include "detail/geometry.hpp"
#include "detail/kernel.hpp"
#include "detail/vertex_links.hpp"
#include "shapequery/error.hpp"

namespace shapequery {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Nef = CGAL::Nef_polyhedron_3<Epeck>;
using ExactMesh = CGAL::Surface_mesh<Epeck::Point_3>;
using InexactMesh = CGAL::Surface_mesh<detail::Kernel::Point_3>;
using detail::Vec3;

/// The triangles of the surface: a polygon fanned about its vertex centroid (the
/// surface mass_properties integrates), or, where that fan folds (a non-convex
/// polygon), about the first of its own vertices from which it is star-shaped.
struct Surface {
  std::vector<double> vertices;   // the mesh's, then the fans' centroids
  std::vector<index_t> triangles;
  std::vector<index_t> source;    // the input face of every triangle
  index_t count() const { return static_cast<index_t>(source.size()); }
};

Surface triangulate(const MeshView& mesh) {
  Surface s;
  s.vertices.assign(mesh.vertices, mesh.vertices + 3 * mesh.n_vertices);
  std::vector<Vec3> p;
  for (index_t f = 0; f < mesh.n_faces; ++f) {
    const index_t k = mesh.face_size(f);
    const index_t* face = mesh.indices + (mesh.is_triangle_mesh() ? 3 * f : mesh.offsets[f]);
    if (k == 3) {
      s.triangles.insert(s.triangles.end(), face, face + 3);
      s.source.push_back(f);
      continue;
    }
    p.clear();
    Vec3 c, newell;
    for (index_t i = 0; i < k; ++i) {
      p.push_back(detail::position(mesh.vertices, face[i]));
      c += p.back();
    }
    c = (1.0 / static_cast<double>(k)) * c;
    for (index_t i = 0; i < k; ++i) newell += detail::cross(p[i] - c, p[(i + 1) % k] - c);
    // Every triangle (apex, p_i, p_i+1) turns the polygon's way: the fan is a star.
    const auto star = [&](const Vec3& apex, index_t skip) {
      for (index_t i = 0; i < k; ++i)
        if (i != skip && (i + 1) % k != skip &&
            !(detail::dot(detail::cross(p[i] - apex, p[(i + 1) % k] - apex), newell) > 0))
          return false;
      return true;
    };
    if (star(c, -1)) {
      const index_t centre = static_cast<index_t>(s.vertices.size() / 3);
      s.vertices.insert(s.vertices.end(), {c.x, c.y, c.z});
      for (index_t i = 0; i < k; ++i) {
        s.triangles.insert(s.triangles.end(), {centre, face[i], face[(i + 1) % k]});
        s.source.push_back(f);
      }
      continue;
    }
    index_t apex = 0;
    while (apex < k && !star(p[apex], apex)) ++apex;
    if (apex == k)
      throw InvalidInput("convex_decomposition: faces[" + std::to_string(f) + "] (" +
                         std::to_string(k) + " vertices) is star-shaped neither from its vertex "
                         "centroid nor from a vertex; triangulate it first");
    for (index_t j = 1; j + 1 < k; ++j) {
      s.triangles.insert(s.triangles.end(),
                         {face[apex], face[(apex + j) % k], face[(apex + j + 1) % k]});
      s.source.push_back(f);
    }
  }
  return s;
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
void require_embedded(const Surface& t) {
  using Point = detail::Kernel::Point_3;
  InexactMesh sm;
  const index_t n_points = static_cast<index_t>(t.vertices.size() / 3);
  std::vector<InexactMesh::Vertex_index> vertex(static_cast<std::size_t>(n_points));
  for (index_t v = 0; v < n_points; ++v)
    vertex[v] = sm.add_vertex(Point(t.vertices[3 * v], t.vertices[3 * v + 1],
                                    t.vertices[3 * v + 2]));
  const std::vector<index_t>& source = t.source;
  for (index_t f = 0; f < t.count(); ++f) {
    const index_t* tri = t.triangles.data() + 3 * f;
    const auto& p = sm.points();
    if (CGAL::collinear(p[vertex[tri[0]]], p[vertex[tri[1]]], p[vertex[tri[2]]]))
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

/// The signed volume a set of the surface's triangles bounds (about its first vertex).
double signed_volume(const Surface& t, const std::vector<index_t>& triangles) {
  const double* v = t.vertices.data();
  const Vec3 o = detail::position(v, t.triangles[3 * triangles[0]]);
  double six = 0;
  for (index_t f : triangles) {
    const index_t* tri = t.triangles.data() + 3 * f;
    const Vec3 a = detail::position(v, tri[0]) - o, b = detail::position(v, tri[1]) - o,
               c = detail::position(v, tri[2]) - o;
    six += detail::dot(a, detail::cross(b, c));
  }
  return six / 6;
}

/// The triangles of every vertex-connected component (the surface is vertex-manifold,
/// so these are its shells).
std::vector<std::vector<index_t>> component_triangles(const Surface& t) {
  detail::DisjointSets sets(static_cast<index_t>(t.vertices.size() / 3));
  for (index_t f = 0; f < t.count(); ++f) {
    const index_t* tri = t.triangles.data() + 3 * f;
    sets.unite(tri[0], tri[1]);
    sets.unite(tri[0], tri[2]);
  }
  std::vector<std::vector<index_t>> components;
  std::vector<index_t> label(t.vertices.size() / 3, -1);
  for (index_t f = 0; f < t.count(); ++f) {
    index_t& l = label[sets.find(t.triangles[3 * f])];
    if (l < 0) l = static_cast<index_t>(components.size()), components.emplace_back();
    components[l].push_back(f);
  }
  return components;
}

/// The exact Nef polyhedron of the solid one shell bounds (doubles are exact
/// rationals), the shell turned outward first.
Nef filled_shell(const Surface& t, const std::vector<index_t>& triangles) {
  ExactMesh exact;
  std::vector<ExactMesh::Vertex_index> vertex(t.vertices.size() / 3);
  const auto add = [&](index_t v) {
    if (vertex[v] == ExactMesh::null_vertex())
      vertex[v] = exact.add_vertex(
          Epeck::Point_3(t.vertices[3 * v], t.vertices[3 * v + 1], t.vertices[3 * v + 2]));
    return vertex[v];
  };
  const bool inward = signed_volume(t, triangles) < 0;
  for (index_t f : triangles) {
    const index_t* tri = t.triangles.data() + 3 * f;
    exact.add_face(add(tri[0]), add(tri[inward ? 2 : 1]), add(tri[inward ? 1 : 2]));
  }
  return Nef(exact);
}

/// Appends one convex piece (the exact hull of a Nef volume's vertices) and its
/// centres, unless its volume from the rounded vertices is at most `min_volume`.
void add_piece(ConvexDecomposition& out, const std::vector<Epeck::Point_3>& points,
               double min_volume, const Vec3& origin, Vec3& weighted_center,
               Vec3& weighted_surface_center) {
  ExactMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  const index_t first = out.vertices.rows, first_triangle = out.triangles.rows;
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
  if (!(volume > min_volume)) {  // a sliver: flat once rounded
    out.vertices.data.resize(static_cast<std::size_t>(3 * first));
    out.vertices.rows = first;
    out.triangles.data.resize(static_cast<std::size_t>(3 * first_triangle));
    out.triangles.rows = first_triangle;
    ++out.slivers;
    return;
  }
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
  const Surface t = triangulate(mesh);
  require_embedded(t);

  // One Nef polyhedron per component, filled whatever its orientation, combined
  // by symmetric difference: for disjoint embedded shells that is the solid
  // (a shell inside another bounds a cavity), which the volume check below
  // compares with what the orientations say.
  // Nef polyhedra take seconds on a few dozen faces: every step polls for Ctrl-C.
  const detail::CancelPoll cancel;
  const auto poll = [&] { cancel.poll(); };
  const std::vector<std::vector<index_t>> components = component_triangles(t);
  double enclosed = 0;
  Nef nef;
  for (const std::vector<index_t>& component : components) {
    poll();
    enclosed += signed_volume(t, component);
    Nef shell = filled_shell(t, component);
    nef = components.size() == 1 ? std::move(shell) : nef ^ shell;
  }
  enclosed = std::abs(enclosed);  // an inward mesh is turned
  detail::convex_decomposition_3(nef, poll);

  // Walls raised from edges that are reflex by a rounding error (faces of a rotated
  // mesh that were coplanar) cut slivers a rounding error thick: dropped.
  constexpr double sliver_fraction = 1e-14;

  ConvexDecomposition out;
  const Vec3 origin = detail::position(t.vertices.data(), t.triangles[0]);
  Vec3 weighted_center, weighted_surface_center;
  std::vector<Epeck::Point_3> points;
  for (auto c = ++nef.volumes_begin(); c != nef.volumes_end(); ++c) {  // the first is outside
    if (!c->mark()) continue;  // a cavity
    poll();
    CGAL::Polyhedron_3<Epeck> shell;
    nef.convert_inner_shell_to_polyhedron(c->shells_begin(), shell);
    points.assign(shell.points_begin(), shell.points_end());
    add_piece(out, points, sliver_fraction * enclosed, origin, weighted_center,
              weighted_surface_center);
  }
  if (!(out.volume > 0)) throw DegenerateInput("convex_decomposition: the mesh encloses no volume");
  // A component wound against the nesting (an inward shell outside any other, an
  // outward one inside a shell) makes the solid differ from the enclosed volume.
  if (!(std::abs(out.volume - enclosed) <= 1e-9 * enclosed))
    throw InvalidInput("convex_decomposition: the solid's volume " + std::to_string(out.volume) +
                       " differs from the enclosed (signed) volume " + std::to_string(enclosed) +
                       ": the mesh's components are oriented inconsistently with each other");
  const Vec3 center = origin + (1 / out.volume) * weighted_center;
  const Vec3 surface_center = origin + (1 / out.volume) * weighted_surface_center;
  out.center = {center.x, center.y, center.z};
  out.surface_center = {surface_center.x, surface_center.y, surface_center.z};
  return out;
}

}  // namespace shapequery
