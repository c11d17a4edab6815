#include "shapequery/mesh.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "detail/checks.hpp"
#include "shapequery/error.hpp"

namespace shapequery {
namespace {

[[noreturn]] void fail(const std::string& message) { throw InvalidInput(message); }

std::string format_row(const double* p) {
  std::ostringstream s;
  s << '(' << p[0] << ", " << p[1] << ", " << p[2] << ')';
  return s.str();
}

void check_vertices(const MeshView& mesh) {
  if (mesh.n_vertices < 0) fail("vertices: negative count " + std::to_string(mesh.n_vertices));
  if (mesh.n_vertices > 0 && mesh.vertices == nullptr) fail("vertices: null pointer");
  const double* v = mesh.vertices;
  const std::size_t n = static_cast<std::size_t>(mesh.n_vertices) * 3;
  // x - x is NaN exactly when x is NaN or infinite: one branch-free sweep, then
  // a second look only to name the offending row.
  double probe = 0;
  for (std::size_t i = 0; i < n; ++i) probe += v[i] - v[i];
  if (probe == 0) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) {
      const std::size_t row = i / 3;
      fail("vertices[" + std::to_string(row) + "] is not finite: " + format_row(v + 3 * row));
    }
}

}  // namespace

namespace detail {

void fail_face_index(const MeshView& mesh, index_t face) {
  const index_t* idx = mesh.indices + mesh.face_begin(face);
  for (index_t i = 0; i < mesh.face_size(face); ++i) {
    const index_t value = idx[i];
    if (value < 0)
      fail("faces[" + std::to_string(face) + "] has a negative vertex index " +
           std::to_string(value));
    if (value >= mesh.n_vertices)
      fail("faces[" + std::to_string(face) + "] refers to vertex " + std::to_string(value) +
           ", outside [0, " + std::to_string(mesh.n_vertices) + ")");
  }
  fail("faces[" + std::to_string(face) + "]: invalid vertex index");
}

void check_mesh_layout(const MeshView& mesh) {
  check_vertices(mesh);
  if (mesh.n_faces < 0) fail("faces: negative count " + std::to_string(mesh.n_faces));
  if (mesh.n_faces > 0 && mesh.indices == nullptr) fail("faces: null index pointer");
  if (mesh.is_triangle_mesh()) return;
  const index_t* off = mesh.offsets;
  if (off[0] != 0) fail("offsets[0] must be 0, got " + std::to_string(off[0]));
  for (index_t f = 0; f < mesh.n_faces; ++f) {
    const index_t size = off[f + 1] - off[f];
    if (size < 3)
      fail("faces[" + std::to_string(f) + "] has " + std::to_string(size < 0 ? 0 : size) +
           " vertices; a face needs at least 3" +
           (size < 0 ? " (offsets decrease at " + std::to_string(f + 1) + ")" : std::string()));
  }
}

}  // namespace detail

void check_mesh(const MeshView& mesh) {
  detail::check_mesh_layout(mesh);
  // Unsigned comparison catches negative indices too; OR-reduce, then locate.
  const auto n = static_cast<std::uint64_t>(mesh.n_vertices);
  const std::size_t count = static_cast<std::size_t>(mesh.n_corners());
  bool bad = false;
  for (std::size_t i = 0; i < count; ++i) bad |= static_cast<std::uint64_t>(mesh.indices[i]) >= n;
  if (!bad) return;
  for (index_t f = 0; f < mesh.n_faces; ++f)
    for (index_t i = mesh.face_begin(f); i < mesh.face_begin(f) + mesh.face_size(f); ++i)
      if (static_cast<std::uint64_t>(mesh.indices[i]) >= n) detail::fail_face_index(mesh, f);
}

}  // namespace shapequery
