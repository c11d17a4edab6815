#include "shapequery/dual_shape.hpp"

#include <CGAL/Fixed_alpha_shape_3.h>
#include <CGAL/Fixed_alpha_shape_cell_base_3.h>
#include <CGAL/Fixed_alpha_shape_vertex_base_3.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "detail/regular_triangulation.hpp"
#include "shapequery/error.hpp"
#include "shapequery/union_volume.hpp"

namespace shapequery {

namespace {

using detail::Kernel;
// A regular triangulation whose vertices and cells carry the alpha-shape
// classification (and the vertex its input index); hidden points discarded.
using Vb = CGAL::Triangulation_vertex_base_with_info_3<
    index_t, Kernel,
    CGAL::Fixed_alpha_shape_vertex_base_3<Kernel,
                                          CGAL::Regular_triangulation_vertex_base_3<Kernel>>>;
using Cb = CGAL::Fixed_alpha_shape_cell_base_3<
    Kernel, CGAL::Regular_triangulation_cell_base_3<Kernel, CGAL::Triangulation_cell_base_3<Kernel>,
                                                    CGAL::Discard_hidden_points>>;
using Rt = CGAL::Regular_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<Vb, Cb>>;
using AlphaShape = CGAL::Fixed_alpha_shape_3<Rt>;

template <std::size_t K>
void append_sorted(std::vector<std::array<index_t, K>>& rows, std::vector<index_t>& flat) {
  std::sort(rows.begin(), rows.end());
  flat.reserve(rows.size() * K);
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
}

}  // namespace

SimplicialComplex dual_shape(const PointsView& centers, const double* radii) {
  check_balls(centers, radii);
  std::vector<double> weights(static_cast<std::size_t>(centers.n));
  for (index_t i = 0; i < centers.n; ++i) weights[i] = radii[i] * radii[i];
  Rt rt;
  detail::insert_points<Rt, 3>(rt, centers, weights.data());
  if (rt.dimension() < 3)
    throw DegenerateInput("centers: the dual shape needs balls whose centres span 3-D; got " +
                          std::to_string(centers.n) + " balls (" +
                          std::to_string(rt.number_of_vertices()) +
                          " after hidden and identical ones) spanning " +
                          std::to_string(std::max(rt.dimension(), 0)) + " dimensions");
  // Merged identical balls: every vertex named by the smallest of its inputs.
  detail::map_vertices(rt, rt.finite_vertex_handles(), centers, weights.data(),
                       static_cast<index_t>(rt.number_of_vertices()));
  const AlphaShape shape(rt, 0);  // takes rt's contents (swap)

  SimplicialComplex out;
  for (auto v : shape.finite_vertex_handles())
    if (shape.classify(v) != AlphaShape::EXTERIOR) out.vertices.push_back(v->info());
  std::sort(out.vertices.begin(), out.vertices.end());

  // One pass over each kind of simplex (CGAL's get_alpha_shape_* walk them
  // once per classification).
  std::vector<std::array<index_t, 2>> edges;
  for (auto it = shape.finite_edges_begin(); it != shape.finite_edges_end(); ++it) {
    if (shape.classify(*it) == AlphaShape::EXTERIOR) continue;
    std::array<index_t, 2> r{it->first->vertex(it->second)->info(),
                             it->first->vertex(it->third)->info()};
    std::sort(r.begin(), r.end());
    edges.push_back(r);
  }
  append_sorted(edges, out.edges);

  std::vector<std::array<index_t, 3>> triangles;
  for (auto it = shape.finite_facets_begin(); it != shape.finite_facets_end(); ++it) {
    if (shape.classify(*it) == AlphaShape::EXTERIOR) continue;
    std::array<index_t, 3> r{};
    for (int k = 0, m = 0; k < 4; ++k)
      if (k != it->second) r[m++] = it->first->vertex(k)->info();
    std::sort(r.begin(), r.end());
    triangles.push_back(r);
  }
  append_sorted(triangles, out.triangles);

  std::vector<std::array<index_t, 4>> tetrahedra;
  std::vector<AlphaShape::Cell_handle> cs;
  shape.get_alpha_shape_cells(std::back_inserter(cs), AlphaShape::INTERIOR);
  for (auto c : cs) {
    std::array<index_t, 4> r{};
    for (int k = 0; k < 4; ++k) r[k] = c->vertex(k)->info();
    std::sort(r.begin(), r.end());
    tetrahedra.push_back(r);
  }
  append_sorted(tetrahedra, out.tetrahedra);
  return out;
}

}  // namespace shapequery
