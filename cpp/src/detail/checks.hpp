// The parts of check_mesh that queries run up front; the vertex-index range
// check is fused into visit_faces, which reads every index anyway.
#pragma once

#include "shapequery/types.hpp"

namespace shapequery::detail {

/// Finite coordinates, non-negative counts, well-formed offsets (faces of at
/// least 3 vertices). Throws InvalidInput naming the first offending element.
void check_mesh_layout(const MeshView& mesh);

/// Throws InvalidInput for the first out-of-range index of `face`.
[[noreturn]] void fail_face_index(const MeshView& mesh, index_t face);

}  // namespace shapequery::detail
