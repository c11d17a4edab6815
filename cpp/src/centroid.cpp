#include "shapequery/centroid.hpp"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "detail/geometry.hpp"
#include "detail/inside_test.hpp"
#include "detail/mass_integrals.hpp"
#include "detail/parallel.hpp"
#include "shapequery/convex_decomposition.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery {

Centroid centroid(const MeshView& mesh, const CentroidOptions& options) {
  detail::check_mesh_layout(mesh);
  Centroid c;
  switch (options.method) {
    case CentroidMethod::vertices: {
      check_mesh(mesh);
      std::vector<char> used(static_cast<std::size_t>(mesh.n_vertices), 0);
      const index_t corners = mesh.n_corners();
      for (index_t i = 0; i < corners; ++i) used[mesh.indices[i]] = 1;
      double sum[3] = {0, 0, 0};
      index_t count = 0;
      for (index_t v = 0; v < mesh.n_vertices; ++v)
        if (used[v]) {
          for (int i = 0; i < 3; ++i) sum[i] += mesh.vertices[3 * v + i];
          ++count;
        }
      if (count == 0) throw DegenerateInput("mesh has no faces: no vertex is used");
      for (int i = 0; i < 3; ++i) c.point[i] = sum[i] / static_cast<double>(count);
      return c;
    }
    case CentroidMethod::surface: {
      const detail::FaceIntegrals in = detail::face_integrals(mesh);
      if (!(in.total.area > 0)) throw DegenerateInput("mesh has zero surface area");
      for (int i = 0; i < 3; ++i)
        c.point[i] = in.total.origin[i] + in.total.surface[i] / in.total.area;
      return c;
    }
    case CentroidMethod::volume: {
      const MassPropertiesResult r = mass_properties(mesh, {1.0, options.closure, false});
      c.point = r.total.center_of_mass;
      return c;
    }
    case CentroidMethod::convex_decomposition:
      c.point = convex_decomposition(mesh).center;
      return c;
    case CentroidMethod::monte_carlo: {
      if (options.samples < 1)
        throw InvalidInput("samples must be at least 1, got " + std::to_string(options.samples));
      detail::require_even_edges(mesh);
      const detail::InsideTest inside(mesh);
      const double* box = inside.bbox();
      std::mt19937_64 rng(options.seed);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const index_t n = options.samples;
      std::vector<double> points(static_cast<std::size_t>(3 * n));
      for (index_t s = 0; s < n; ++s)
        for (int i = 0; i < 3; ++i)
          points[3 * s + i] = box[i] + (box[3 + i] - box[i]) * unit(rng);
      std::vector<char> in(static_cast<std::size_t>(n), 0);
      detail::parallel_for(n, detail::worker_count(n, 1024), [&](int, index_t begin, index_t end) {
        for (index_t s = begin; s < end; ++s) in[s] = inside(points.data() + 3 * s);
      });
      // Mean and variance about the box centre (Welford would not parallelise
      // better; the shift keeps the sums small).
      double sum[3] = {0, 0, 0}, squares[3] = {0, 0, 0};
      index_t count = 0;
      for (index_t s = 0; s < n; ++s) {
        if (!in[s]) continue;
        ++count;
        for (int i = 0; i < 3; ++i) {
          const double x = points[3 * s + i] - 0.5 * (box[i] + box[3 + i]);
          sum[i] += x;
          squares[i] += x * x;
        }
      }
      c.samples = n;
      c.inside = count;
      if (count == 0)
        throw DegenerateInput("no sample of " + std::to_string(n) +
                              " fell inside the mesh; draw more samples");
      const double k = static_cast<double>(count);
      for (int i = 0; i < 3; ++i) {
        const double mean = sum[i] / k;
        const double var = count > 1 ? std::max(0.0, (squares[i] - k * mean * mean) / (k - 1)) : 0.0;
        c.point[i] = 0.5 * (box[i] + box[3 + i]) + mean;
        c.standard_error[i] = std::sqrt(var / k);
      }
      return c;
    }
  }
  throw InvalidInput("unknown centroid method");
}

}  // namespace shapequery
