// Combinatorial topology of a polygon mesh, counted on the polygons as given.
#pragma once

#include <vector>

#include "shapequery/export.hpp"
#include "shapequery/types.hpp"

namespace shapequery {

/// Counts and flags of a mesh. Definitions (fixed here because peers differ):
/// - vertices: referenced vertices only; edges: distinct unordered vertex pairs
///   of consecutive face corners (a repeated consecutive vertex gives an edge
///   (a, a)); faces: as given, never triangulated.
/// - components: faces connected through shared vertices;
///   edge_connected_components: faces connected through shared edges.
/// - boundary edge: an edge of exactly one face; non-manifold edge: of three or more.
/// - boundary_loops: connected components of the graph of boundary edges.
/// - a vertex is non-manifold when its faces form more than one fan (faces
///   around a vertex linked through the edges at that vertex).
/// - is_closed: at least one face and every edge has exactly two faces.
/// - is_oriented: no directed edge (a -> b) is used by two faces.
/// - genus: sum over components of (2 - chi_c - b_c) / 2 with b_c the boundary
///   loops of component c; defined (has_genus) only for edge- and vertex-manifold,
///   oriented meshes.
struct Topology {
  index_t vertices = 0;
  index_t edges = 0;
  index_t faces = 0;
  index_t euler_characteristic = 0;
  index_t components = 0;
  index_t edge_connected_components = 0;
  index_t boundary_edges = 0;
  index_t boundary_loops = 0;
  index_t non_manifold_edges = 0;
  index_t non_manifold_vertices = 0;
  index_t unreferenced_vertices = 0;
  bool is_closed = false;
  bool is_edge_manifold = true;
  bool is_vertex_manifold = true;
  bool is_oriented = true;
  bool has_genus = false;
  index_t genus = 0;
  /// Component label (0..components-1, vertex-connected) of every face.
  std::vector<index_t> face_components;
};

/// Topology of a polygon mesh; empty input gives all zeros (chi = 0, not closed).
/// @throws InvalidInput if the mesh breaks the MeshView contract
SHAPEQUERY_EXPORT Topology topology(const MeshView& mesh);

}  // namespace shapequery
