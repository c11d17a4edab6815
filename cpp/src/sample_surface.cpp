#include "shapequery/sample_surface.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "detail/checks.hpp"
#include "detail/geometry.hpp"
#include "detail/parallel.hpp"
#include "shapequery/error.hpp"

namespace shapequery {
namespace {

using detail::Vec3;

constexpr index_t block_size = index_t{1} << 16;

/// Vertex centroid of a polygon (the apex of its fan).
template <class K>
Vec3 fan_apex(const double* vertices, const index_t* face, K size) {
  Vec3 c;
  for (index_t i = 0; i < size; ++i) c += detail::position(vertices, face[i]);
  return (1.0 / static_cast<double>(size)) * c;
}

/// Area of a face as sampled: the triangle's, or the sum of its fan triangles'.
template <class K>
double sampled_area(const double* vertices, const index_t* face, K size) {
  if constexpr (detail::is_triangle_size<K>) {
    return 0.5 * detail::norm(detail::newell_vector(vertices, face, size));
  } else {
    const index_t k = size;
    if (k == 3) return 0.5 * detail::norm(detail::newell_vector(vertices, face, detail::TriangleSize{}));
    const Vec3 c = fan_apex(vertices, face, size);
    double area = 0;
    for (index_t i = 0; i < k; ++i) {
      const Vec3 a = detail::position(vertices, face[i]) - c;
      const Vec3 b = detail::position(vertices, face[i + 1 < k ? i + 1 : 0]) - c;
      area += 0.5 * detail::norm(detail::cross(a, b));
    }
    return area;
  }
}

/// A uniform point of the triangle (a, b, c) from two uniform numbers in [0, 1).
inline Vec3 in_triangle(const Vec3& a, const Vec3& b, const Vec3& c, double u, double v) {
  const double s = std::sqrt(u);
  return (1 - s) * a + (s * (1 - v)) * b + (s * v) * c;
}

}  // namespace

SurfaceSamples sample_surface(const MeshView& mesh, index_t count,
                              const SampleSurfaceOptions& options) {
  detail::check_mesh_layout(mesh);
  if (count < 0) throw InvalidInput("count must be >= 0, got " + std::to_string(count));
  SurfaceSamples out;
  out.points = Matrix<double, 3>(count);
  out.face_index.resize(static_cast<std::size_t>(count));
  if (count == 0) return out;

  // One pass over the faces: the running sum of their areas (indices checked on the way).
  std::vector<double> cumulative(static_cast<std::size_t>(mesh.n_faces));
  {
    const int workers = detail::worker_count(mesh.n_faces);
    std::vector<double> partial(static_cast<std::size_t>(workers) + 1, 0.0);
    detail::parallel_for(mesh.n_faces, workers, [&](int w, index_t begin, index_t end) {
      double sum = 0;
      detail::visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
        sum += sampled_area(mesh.vertices, face, size);
        cumulative[f] = sum;
      });
      partial[w + 1] = sum;
    });
    for (int w = 1; w <= workers; ++w) partial[w] += partial[w - 1];
    detail::parallel_for(mesh.n_faces, workers, [&](int w, index_t begin, index_t end) {
      for (index_t f = begin; f < end; ++f) cumulative[f] += partial[w];
    });
  }
  const double total = mesh.n_faces ? cumulative.back() : 0.0;
  if (!(total > 0) || !std::isfinite(total))
    throw DegenerateInput("mesh has surface area " + std::to_string(total) +
                          " (" + std::to_string(mesh.n_faces) + " faces): nothing to sample");

  const index_t n_blocks = (count + block_size - 1) / block_size;
  detail::parallel_for(n_blocks, detail::worker_count(count, block_size),
                       [&](int, index_t first_block, index_t last_block) {
    for (index_t b = first_block; b < last_block; ++b) {
      std::seed_seq seq{static_cast<std::uint32_t>(options.seed),
                        static_cast<std::uint32_t>(options.seed >> 32),
                        static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32)};
      std::mt19937_64 gen(seq);
      std::uniform_real_distribution<double> uniform(0.0, 1.0);
      const index_t end = std::min(count, (b + 1) * block_size);
      for (index_t i = b * block_size; i < end; ++i) {
        const double target = uniform(gen) * total;
        // the first face whose running sum exceeds target (zero-area faces never do)
        index_t f = std::upper_bound(cumulative.begin(), cumulative.end(), target) -
                    cumulative.begin();
        if (f >= mesh.n_faces) f = mesh.n_faces - 1;
        while (f > 0 && cumulative[f] == cumulative[f - 1]) --f;  // rounding at the end
        const index_t k = mesh.face_size(f);
        const index_t* face = mesh.indices + mesh.face_begin(f);
        const double u = uniform(gen), v = uniform(gen);
        Vec3 p;
        if (k == 3) {
          p = in_triangle(detail::position(mesh.vertices, face[0]),
                          detail::position(mesh.vertices, face[1]),
                          detail::position(mesh.vertices, face[2]), u, v);
        } else {
          // the fan triangle: by its share of the face's area
          const Vec3 c = fan_apex(mesh.vertices, face, k);
          const double face_area = cumulative[f] - (f ? cumulative[f - 1] : 0.0);
          double pick = uniform(gen) * face_area, acc = 0;
          index_t j = 0;
          for (; j < k; ++j) {
            const Vec3 a = detail::position(mesh.vertices, face[j]) - c;
            const Vec3 e = detail::position(mesh.vertices, face[j + 1 < k ? j + 1 : 0]) - c;
            const double t = 0.5 * detail::norm(detail::cross(a, e));
            acc += t;
            if (t > 0 && pick < acc) break;
          }
          if (j == k) {  // rounding: the last triangle of positive area
            for (j = k - 1; j > 0; --j) {
              const Vec3 a = detail::position(mesh.vertices, face[j]) - c;
              const Vec3 e = detail::position(mesh.vertices, face[j + 1 < k ? j + 1 : 0]) - c;
              if (detail::norm(detail::cross(a, e)) > 0) break;
            }
          }
          p = in_triangle(c, detail::position(mesh.vertices, face[j]),
                          detail::position(mesh.vertices, face[j + 1 < k ? j + 1 : 0]), u, v);
        }
        double* row = out.points.row(i);
        row[0] = p.x;
        row[1] = p.y;
        row[2] = p.z;
        out.face_index[static_cast<std::size_t>(i)] = f;
      }
    }
  });
  return out;
}

}  // namespace shapequery
