#include "shapequery/mass_properties.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "detail/checks.hpp"
#include "detail/closure.hpp"
#include "detail/mass_integrals.hpp"
#include "detail/vertex_links.hpp"
#include "shapequery/error.hpp"
#include "shapequery/mesh.hpp"
#include "shapequery/topology.hpp"

namespace shapequery {

namespace {

std::string plural(index_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// The record of a solid from its integrals; NaN centre and inertia when the
/// volume vanishes (the caller decides whether that is an error).
MassProperties solid(const detail::Moments& mo, double density, bool is_solid) {
  MassProperties p;
  const double sign = mo.volume < 0 ? -1.0 : 1.0;
  p.inverted = mo.volume < 0;
  p.is_solid = is_solid;
  p.volume = sign * mo.volume;
  p.mass = density * p.volume;
  p.area = mo.area;
  for (int i = 0; i < 3; ++i)
    p.surface_centroid[i] = mo.area > 0 ? mo.origin[i] + mo.surface[i] / mo.area
                                        : std::numeric_limits<double>::quiet_NaN();
  const double V = p.volume;
  double d[3], S[3][3];
  for (int i = 0; i < 3; ++i) {
    d[i] = sign * mo.first[i] / V;  // NaN when V == 0
    p.center_of_mass[i] = mo.origin[i] + d[i];
  }
  const int pair[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int i = 0; i < 3; ++i) S[i][i] = sign * mo.second[i] - V * d[i] * d[i];
  for (int j = 0; j < 3; ++j) {
    const int a = pair[j][0], b = pair[j][1];
    S[a][b] = S[b][a] = sign * mo.second[3 + j] - V * d[a] * d[b];
  }
  const double trace = S[0][0] + S[1][1] + S[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.inertia[3 * i + j] = density * ((i == j ? trace : 0) - S[i][j]);
  return p;
}

}  // namespace

MassPropertiesResult mass_properties(const MeshView& mesh, const MassPropertiesOptions& options) {
  detail::check_mesh_layout(mesh);
  if (!(std::isfinite(options.density) && options.density > 0)) {
    std::ostringstream s;
    s << "density must be finite and positive, got " << options.density;
    throw InvalidInput(s.str());
  }
  if (mesh.n_faces == 0) throw DegenerateInput("mesh has no faces: it bounds no solid");

  std::vector<index_t> labels;
  index_t n_labels = 0;
  if (options.per_component) {
    check_mesh(mesh);  // topology reads every index before the integration does
    Topology t = topology(mesh);
    labels = std::move(t.face_components);
    n_labels = t.components;
  }
  detail::FaceIntegrals in =
      detail::face_integrals(mesh, labels.empty() ? nullptr : labels.data(), n_labels,
                             options.closure == Closure::manifold);
  const bool balanced = in.fingerprint == 0;

  MassPropertiesResult result;
  // The default check: the fingerprint and, when it is zero, no directed edge
  // used twice (closed + edge-manifold + consistently oriented); the exact
  // count only to name the edges of a mesh that fails.
  const bool fast_manifold = options.closure == Closure::manifold && balanced &&
                             detail::directed_edges_unique(mesh, std::move(in.edge_blocks));
  if (fast_manifold) {
    result.boundary_edges = 0;
    result.non_manifold_edges = 0;
  } else if (options.closure == Closure::manifold ||
             (options.closure == Closure::cycle && !balanced)) {
    const detail::VertexLinks links = detail::vertex_links(mesh);
    result.boundary_edges = links.boundary_edges;
    result.non_manifold_edges = links.non_manifold_edges;
    const bool manifold = links.boundary_edges == 0 && links.non_manifold_edges == 0;
    const bool ok = options.closure == Closure::manifold ? manifold && links.is_oriented : balanced;
    if (!ok) {
      std::string why;
      if (links.boundary_edges) why += plural(links.boundary_edges, "boundary edge");
      if (links.non_manifold_edges)
        why += (why.empty() ? "" : ", ") +
               plural(links.non_manifold_edges, "non-manifold edge") + " (of 3 or more faces)";
      if (!links.is_oriented)
        why += std::string(why.empty() ? "" : ", ") +
               "edges used twice in the same direction (inconsistent orientation" +
               (links.non_manifold_edges ? ", or faces around a non-manifold edge)" : ")");
      if (why.empty()) why = "unmatched directed edges";
      throw NotClosed("mesh is not closed: " + why +
                      "; it bounds no solid (the closure option 'none' integrates anyway)");
    }
  }
  const bool is_solid = options.closure == Closure::none ? balanced : true;

  result.total = solid(in.total, options.density, is_solid);
  // No volume to rounding: |V| against area^1.5 (their ratio is largest, about
  // 0.09, for a ball), so a slab counts as a solid down to a relative
  // thickness of about 1e-10.
  const double scale = std::pow(in.total.area, 1.5);
  if (!(result.total.volume > 64 * std::numeric_limits<double>::epsilon() * scale)) {
    std::ostringstream s;
    s << "mesh encloses no volume (|volume| = " << result.total.volume << ", area "
      << in.total.area << "): its centre of mass is undefined";
    throw DegenerateInput(s.str());
  }
  for (const detail::Moments& c : in.components)
    result.components.push_back(solid(c, options.density, is_solid));
  return result;
}

}  // namespace shapequery
