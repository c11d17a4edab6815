// Shared vocabulary of the shapequery C++ API: index type, owning matrices and
// non-owning views (of values and of meshes). Standard library only.
//
// A function reads the memory of its views several times (it checks, then computes), so
// that memory must not change while the function runs: another thread that writes it
// meanwhile is a data race, and may make the function read out of bounds. The Python
// bindings guarantee it by handing the core only memory no one can write (frozen arrays,
// or copies taken at the call).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shapequery {

/// Every index and count in the API is a signed 64-bit integer (numpy's int64).
using index_t = std::int64_t;

/// Owning, row-major matrix with a fixed number of columns.
/// `data` holds rows * Cols values; the binding hands it to numpy without a copy.
template <class T, int Cols>
struct Matrix {
  static constexpr int cols = Cols;
  std::vector<T> data;
  index_t rows = 0;

  Matrix() = default;
  explicit Matrix(index_t n_rows, T fill = T{})
      : data(static_cast<std::size_t>(n_rows) * Cols, fill), rows(n_rows) {}

  T& operator()(index_t r, int c) { return data[static_cast<std::size_t>(r) * Cols + c]; }
  const T& operator()(index_t r, int c) const {
    return data[static_cast<std::size_t>(r) * Cols + c];
  }
  T* row(index_t r) { return data.data() + static_cast<std::size_t>(r) * Cols; }
  const T* row(index_t r) const { return data.data() + static_cast<std::size_t>(r) * Cols; }
  void push_row(const std::array<T, Cols>& values) {
    data.insert(data.end(), values.begin(), values.end());
    ++rows;
  }
  bool operator==(const Matrix& other) const { return rows == other.rows && data == other.data; }
  bool operator!=(const Matrix& other) const { return !(*this == other); }
};

/// Non-owning view of `n` values, one per point, ball or pole (weights, radii,
/// labels); `data` may be null when `n` is 0. The length travels with the
/// pointer so that the query can check it against the points it belongs to.
template <class T>
struct VectorView {
  const T* data = nullptr;
  index_t n = 0;

  const T& operator[](index_t i) const { return data[i]; }
  bool empty() const { return n == 0; }
};

/// Non-owning view of a polygon mesh.
///
/// Vertices are `n_vertices x 3` row-major doubles. Faces are either triangles
/// (`offsets == nullptr`, `indices` holds `3 * n_faces` vertex indices) or
/// polygons in CSR form (`offsets` holds `n_faces + 1` increasing positions into
/// `indices`, starting at 0). Each face lists its vertices in winding order;
/// indices are 0-based. Triangles are the fast path, not the only path.
struct MeshView {
  const double* vertices = nullptr;
  index_t n_vertices = 0;
  const index_t* offsets = nullptr;
  const index_t* indices = nullptr;
  index_t n_faces = 0;

  bool is_triangle_mesh() const { return offsets == nullptr; }
  index_t face_begin(index_t f) const { return offsets ? offsets[f] : 3 * f; }
  index_t face_size(index_t f) const { return offsets ? offsets[f + 1] - offsets[f] : 3; }
  /// Total number of corners (face-vertex incidences).
  index_t n_corners() const { return offsets ? offsets[n_faces] : 3 * n_faces; }
};

/// A triangle mesh view over `n_vertices x 3` positions and `n_faces x 3` indices.
inline MeshView triangle_mesh_view(const double* vertices, index_t n_vertices,
                                   const index_t* triangles, index_t n_faces) {
  return MeshView{vertices, n_vertices, nullptr, triangles, n_faces};
}

/// A polygon mesh view: `offsets` has `n_faces + 1` entries into `indices`.
inline MeshView polygon_mesh_view(const double* vertices, index_t n_vertices,
                                  const index_t* offsets, const index_t* indices,
                                  index_t n_faces) {
  return MeshView{vertices, n_vertices, offsets, indices, n_faces};
}

}  // namespace shapequery
