#include "shapequery/in_convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/geometry.hpp"
#include "detail/hull3.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"

namespace shapequery {

namespace {

using detail::Vec3;

// A cube map of directions: cell of a non-zero vector, and the centre of a cell.
struct CubeMap {
  int res;
  index_t cell(const Vec3& u) const {
    const double ax = std::abs(u.x), ay = std::abs(u.y), az = std::abs(u.z);
    int face;
    double s, t, m;
    if (ax >= ay && ax >= az) face = u.x > 0 ? 0 : 1, s = u.y, t = u.z, m = ax;
    else if (ay >= az) face = u.y > 0 ? 2 : 3, s = u.z, t = u.x, m = ay;
    else face = u.z > 0 ? 4 : 5, s = u.x, t = u.y, m = az;
    const auto bin = [&](double x) {
      const int b = static_cast<int>((x / m + 1) * 0.5 * res);
      return std::min(std::max(b, 0), res - 1);
    };
    return (static_cast<index_t>(face) * res + bin(s)) * res + bin(t);
  }
  Vec3 centre(index_t cell) const {
    const int t = static_cast<int>(cell % res), s = static_cast<int>((cell / res) % res);
    const int face = static_cast<int>(cell / (index_t{res} * res));
    const double a = (s + 0.5) / res * 2 - 1, b = (t + 0.5) / res * 2 - 1;
    const double sign = face % 2 ? -1.0 : 1.0;
    switch (face / 2) {
      case 0: return {sign, a, b};
      case 1: return {b, sign, a};
      default: return {a, b, sign};
    }
  }
  index_t size() const { return 6 * index_t{res} * res; }
};

}  // namespace

std::vector<std::uint8_t> in_convex_hull(const MeshView& hull_mesh, const PointsView& queries,
                                         const InConvexHullOptions& options) {
  if (!hull_mesh.is_triangle_mesh())
    throw InvalidInput("the hull must be a triangle mesh, got polygons (offsets given)");
  const PointsView vertices = points_view(hull_mesh.vertices, hull_mesh.n_vertices, 3);
  const index_t* triangles = hull_mesh.indices;
  check_points(vertices, "vertices", 4);
  check_points(queries, "queries");
  if (vertices.dim != 3 || queries.dim != 3)
    throw InvalidInput("vertices and queries must have 3 columns");
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw InvalidInput("tolerance must be finite and >= 0, got " +
                       std::to_string(options.tolerance));
  const index_t nv = vertices.n, m = hull_mesh.n_faces;
  if (m < 4) throw InvalidInput("triangles: a closed hull has at least 4, got " + std::to_string(m));
  detail::HullTriangles hull;
  hull.vertices.resize(static_cast<std::size_t>(nv));
  for (index_t i = 0; i < nv; ++i) hull.vertices[i] = i;
  hull.faces.resize(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f)
    for (int c = 0; c < 3; ++c) {
      const index_t v = triangles[3 * f + c];
      if (v < 0 || v >= nv)
        throw InvalidInput("triangles[" + std::to_string(f) + "] refers to vertex " +
                           std::to_string(v) + ", outside [0, " + std::to_string(nv) + ")");
      hull.faces[f][c] = v;
    }
  const auto nb = detail::face_neighbours(hull.faces, nv);
  for (index_t f = 0; f < m; ++f)
    for (int c = 0; c < 3; ++c)
      if (nb[f][c] < 0)
        throw InvalidInput("triangles do not close up: edge (" + std::to_string(hull.faces[f][c]) +
                           ", " + std::to_string(hull.faces[f][(c + 1) % 3]) + ") of triangles[" +
                           std::to_string(f) + "] has no opposite edge");
  const double* V = vertices.data;
  Vec3 centre{};
  for (index_t i = 0; i < nv; ++i) centre += detail::position(V, i);
  centre = (1.0 / static_cast<double>(nv)) * centre;
  const double cp[3] = {centre.x, centre.y, centre.z};
  const auto row = [&](index_t v) { return V + 3 * v; };
  // Groups of exactly coplanar faces: their planes, polar points and adjacency.
  std::vector<char> flat;
  const std::vector<index_t> group = detail::coplanar_groups(vertices, hull, nb, &flat);
  for (index_t f = 0; f < m; ++f) {
    if (flat[f]) continue;  // three collinear vertices (on a crease): no plane
    const auto& t = hull.faces[f];
    if (detail::orientation(row(t[0]), row(t[1]), row(t[2]), cp) >= 0)
      throw InvalidInput("the vertex centroid is not strictly inside triangles[" +
                         std::to_string(f) +
                         "]: not a closed, outward, convex hull (use convex_hull)");
  }
  const index_t G = *std::max_element(group.begin(), group.end()) + 1;
  std::vector<Vec3> normal(static_cast<std::size_t>(G)), polar(static_cast<std::size_t>(G));
  std::vector<double> offset(static_cast<std::size_t>(G));
  std::vector<index_t> anchor(static_cast<std::size_t>(G), -1);
  // A group's plane: the unit normal of its largest triangle (slivers exactly).
  std::vector<double> largest(static_cast<std::size_t>(G), -1.0);
  for (index_t f = 0; f < m; ++f) {
    if (flat[f]) continue;
    const auto& t = hull.faces[f];
    const Vec3 a = detail::position(V, t[0]);
    const double area =
        detail::norm(detail::cross(detail::position(V, t[1]) - a, detail::position(V, t[2]) - a));
    if (area > largest[group[f]]) {
      largest[group[f]] = area;
      normal[group[f]] = detail::unit_normal(row(t[0]), row(t[1]), row(t[2]));
      anchor[group[f]] = t[0];
    }
  }
  for (index_t g = 0; g < G; ++g) {
    if (anchor[g] < 0) throw InvalidInput("triangles: a group of faces without area");
    offset[g] = detail::dot(normal[g], detail::position(V, anchor[g]));
    const double h = offset[g] - detail::dot(normal[g], centre);
    polar[g] = (1.0 / std::max(h, 1e-300)) * normal[g];
  }
  std::vector<std::pair<index_t, index_t>> links;
  for (index_t f = 0; f < m; ++f)
    for (int c = 0; c < 3; ++c)
      if (group[nb[f][c]] != group[f]) links.emplace_back(group[f], group[nb[f][c]]);
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  std::vector<index_t> adj_offsets(static_cast<std::size_t>(G) + 1, 0), adj;
  for (const auto& l : links) ++adj_offsets[l.first + 1], adj.push_back(l.second);
  for (index_t g = 0; g < G; ++g) adj_offsets[g + 1] += adj_offsets[g];
  std::vector<index_t> tri_offsets(static_cast<std::size_t>(G) + 1, 0), tris(static_cast<std::size_t>(m));
  for (index_t f = 0; f < m; ++f) ++tri_offsets[group[f] + 1];
  for (index_t g = 0; g < G; ++g) tri_offsets[g + 1] += tri_offsets[g];
  {
    std::vector<index_t> fill(tri_offsets.begin(), tri_offsets.end() - 1);
    for (index_t f = 0; f < m; ++f) tris[fill[group[f]]++] = f;
  }
  // The exit face of the ray centre + s u: the polar point maximising u . p (the
  // simplex method on the polar polytope: a local maximum is the global one).
  // Nearly coplanar faces of scanned data tie in double: a few sideways moves onto
  // an equal neighbour (never straight back) cross such plateaus; a wrong stop
  // costs only time, as every answer is certified below.
  const auto climb = [&](const Vec3& u, index_t g) {
    double best = detail::dot(u, polar[g]);
    index_t previous = -1;
    for (int sideways = 0;;) {
      index_t next = -1, tie = -1;
      for (index_t k = adj_offsets[g]; k < adj_offsets[g + 1]; ++k) {
        const double v = detail::dot(u, polar[adj[k]]);
        if (v > best) best = v, next = adj[k];
        else if (v == best && adj[k] != previous && tie < 0) tie = adj[k];
      }
      if (next < 0) {
        if (tie < 0 || ++sideways > 16) return g;
        next = tie;
      }
      previous = g;
      g = next;
    }
  };
  const CubeMap map{std::clamp(static_cast<int>(std::sqrt(G / 6.0)), 1, 64)};
  std::vector<index_t> start(static_cast<std::size_t>(map.size()));
  index_t g = 0;
  for (index_t cell = 0; cell < map.size(); ++cell) start[cell] = g = climb(map.centre(cell), g);

  const double tol = options.tolerance;
  const auto signed_distance = [&](index_t h, const Vec3& q) {
    return detail::dot(normal[h], q) - offset[h];
  };
  const auto scan_tolerance = [&](const Vec3& q) {
    for (index_t h = 0; h < G; ++h)
      if (signed_distance(h, q) > tol) return false;
    return true;
  };
  const auto scan_exact = [&](const double* q) {
    for (index_t f = 0; f < m; ++f) {
      const auto& t = hull.faces[f];
      if (detail::orientation(row(t[0]), row(t[1]), row(t[2]), q) > 0) return false;
    }
    return true;
  };
  // Exact certificate of "inside": q in the closed tetrahedron (centre, triangle)
  // of one of the triangles of face group h.
  const auto in_cone = [&](index_t h, const double* q) {
    for (index_t k = tri_offsets[h]; k < tri_offsets[h + 1]; ++k) {
      if (flat[tris[k]]) continue;
      const auto& t = hull.faces[tris[k]];
      const double *a = row(t[0]), *b = row(t[1]), *c = row(t[2]);
      if (detail::orientation(a, b, c, q) <= 0 && detail::orientation(cp, a, b, q) >= 0 &&
          detail::orientation(cp, b, c, q) >= 0 && detail::orientation(cp, c, a, q) >= 0)
        return true;
    }
    return false;
  };
  const auto exact = [&](index_t h, const double* q) {
    bool first = true;
    for (index_t k = tri_offsets[h]; k < tri_offsets[h + 1]; ++k) {
      if (flat[tris[k]]) continue;  // no volume: certifies nothing
      const auto& t = hull.faces[tris[k]];
      const double *a = row(t[0]), *b = row(t[1]), *c = row(t[2]);
      if (first && detail::orientation(a, b, c, q) > 0) return false;
      first = false;
      // q in the closed tetrahedron (centre, a, b, c): certainly inside.
      if (detail::orientation(a, b, c, q) <= 0 && detail::orientation(cp, a, b, q) >= 0 &&
          detail::orientation(cp, b, c, q) >= 0 && detail::orientation(cp, c, a, q) >= 0)
        return true;
    }
    return scan_exact(q);
  };
  std::vector<std::uint8_t> out(static_cast<std::size_t>(queries.n));
  detail::parallel_for(queries.n, detail::worker_count(queries.n, 1 << 14),
                       [&](int, index_t begin, index_t end) {
    for (index_t i = begin; i < end; ++i) {
      const double* qp = queries.row(i);
      const Vec3 q{qp[0], qp[1], qp[2]};
      const Vec3 u = q - centre;
      if (u.x == 0 && u.y == 0 && u.z == 0) {
        out[i] = 1;
        continue;
      }
      const index_t h = climb(u, start[map.cell(u)]);
      if (options.exact) {
        out[i] = exact(h, qp);
        continue;
      }
      // Outside is certain when one plane is farther than tol; inside when the exact
      // cone test of the face found succeeds; otherwise every face decides.
      const double s = signed_distance(h, q);
      out[i] = s > tol ? 0 : (s <= 0 && in_cone(h, qp)) ? 1 : scan_tolerance(q);
    }
  });
  return out;
}

}  // namespace shapequery
