// The volume and surface integrals behind mass_properties and centroid: one
// pass over the faces, shared by both. Private to the library.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "detail/closure.hpp"
#include "shapequery/types.hpp"

namespace shapequery::detail {

/// Integrals of a closed surface's solid (by the divergence theorem, so signed:
/// negative for an inward-wound surface) and of the surface itself, about `origin`.
struct Moments {
  double volume = 0;                 ///< integral of 1 dV
  std::array<double, 3> first{};     ///< integral of r dV
  std::array<double, 6> second{};    ///< integral of xx, yy, zz, xy, yz, zx dV
  double area = 0;                   ///< integral of 1 dA
  std::array<double, 3> surface{};   ///< integral of r dA
  std::array<double, 3> origin{};

  /// The same integrals about another origin (the parallel-axis shift).
  Moments about(const std::array<double, 3>& new_origin) const;
  Moments& operator+=(const Moments& other);  ///< other must share the origin
};

struct FaceIntegrals {
  Moments total;                    ///< about a vertex of the first face
  std::vector<Moments> components;  ///< about a vertex of each's first face; when labels given
  /// Sum over directed edges (a, b) of h(a, b) with h(a, b) = -h(b, a): zero
  /// when every directed edge is matched by its reverse.
  std::uint64_t fingerprint = 0;
  /// When asked for (and the mesh fits 32-bit keys): per worker of the pass,
  /// its directed edges (a, b) with a < b, the input of the default closure
  /// check (directed_edges_unique).
  std::vector<EdgeBlocks> edge_blocks;
};

/// Integrates every face of a mesh that passed check_mesh_layout (indices are
/// checked on the way). With `labels` (face -> component in [0, n_labels)),
/// also per component.
FaceIntegrals face_integrals(const MeshView& mesh, const index_t* labels = nullptr,
                             index_t n_labels = 0, bool collect_edges = false);

}  // namespace shapequery::detail
