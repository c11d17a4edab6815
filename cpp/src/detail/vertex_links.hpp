// What the faces around each vertex say about the mesh's edges: one pass,
// parallel over vertices, serves every query that needs edge multiplicities
// (angle deficits, topology). No hashing and no global edge list: the corners
// of each vertex are grouped by a counting sort, and each vertex looks at its
// link (the previous and next vertex of each of its corners) on its own.
#pragma once

#include <cstdint>
#include <vector>

#include "shapequery/types.hpp"

namespace shapequery::detail {

struct VertexLinks {
  /// Distinct edges at every vertex (an edge (a, a) counts twice at a).
  std::vector<index_t> degree;
  /// Corners (face incidences) of every vertex.
  std::vector<index_t> corners;
  /// Sum of the interior angles at every vertex; only when asked for.
  std::vector<double> angle_sums;
  /// Fans at every vertex: groups of its corners linked through shared edges
  /// at the vertex (0 for a vertex in no face). Only when asked for.
  std::vector<std::int32_t> fans;
  index_t edges = 0;               ///< distinct undirected edges
  index_t boundary_edges = 0;      ///< edges of one face
  index_t non_manifold_edges = 0;  ///< edges of three or more faces
  bool is_oriented = true;         ///< no directed edge used twice
  /// The boundary edges as (lower, upper) pairs, flattened. Only with fans.
  std::vector<index_t> boundary;
  /// Pairs of faces that share an edge, flattened; only when asked for
  /// (edge-connected components of meshes with non-manifold vertices).
  std::vector<index_t> face_pairs;
};

struct VertexLinksOptions {
  bool fans = false;        ///< count fans, list boundary edges
  bool face_pairs = false;  ///< list pairs of faces sharing an edge
  /// Sum the corner angles of a triangle mesh in the per-vertex pass (from the
  /// positions of each corner's neighbours; no scatter).
  bool triangle_angles = false;
};

/// Analyses the links of all vertices of a valid mesh.
VertexLinks vertex_links(const MeshView& mesh, const VertexLinksOptions& options = {});

}  // namespace shapequery::detail
