// The weighted alpha complex at alpha = 0 of a regular triangulation (the dual
// shape), with the per-cell and per-facet flags the medial axis of the union reads.
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "detail/cancel.hpp"
#include "detail/parallel.hpp"
#include "shapequery/simplicial_complex.hpp"

namespace shapequery::detail {

/// The complex, and the triangulation's cells (numbered by their info) with a
/// flag per cell (in the complex) and per facet (4 * cell + index: in the complex).
template <class Cell>
struct AlphaComplex {
  SimplicialComplex complex;
  std::vector<Cell> cells;
  std::vector<char> cell_in;
  std::vector<char> facet_in;
};

template <std::size_t K>
void append_sorted(std::vector<std::array<index_t, K>>& rows,
                   Matrix<index_t, static_cast<int>(K)>& out) {
  std::sort(rows.begin(), rows.end());
  out.data.reserve(rows.size() * K);
  for (const auto& r : rows) out.push_row(r);
}

template <std::size_t K>
std::array<index_t, K> sorted_row(std::array<index_t, K> r) {
  std::sort(r.begin(), r.end());
  return r;
}

/// The weighted alpha complex at alpha = 0, classified the way CGAL's
/// Fixed_alpha_shape_3 does (a simplex is in it when a coface is, or when it
/// is Gabriel -- no vertex of a coface inside its smallest orthogonal sphere --
/// and that sphere's squared radius is <= 0), with the same exact
/// predicates, but on flat arrays indexed by cell number instead of an edge
/// map, and in parallel: a sixth of Fixed_alpha_shape_3's time.
/// `grow` > 0 classifies as if every weight were grown by it (alpha = grow).
template <class Tr>
AlphaComplex<typename Tr::Cell_handle> alpha_complex_at_zero(Tr& tr, index_t n, double grow = 0) {
  using Cell = typename Tr::Cell_handle;
  const auto compare = tr.geom_traits().compare_weighted_squared_radius_3_object();
  const typename Tr::Geom_traits::FT alpha(grow);

  std::vector<Cell> cells;
  cells.reserve(tr.tds().number_of_cells());
  for (auto c : tr.all_cell_handles()) {
    c->info() = static_cast<index_t>(cells.size());
    cells.push_back(c);
  }
  const auto m = static_cast<index_t>(cells.size());
  std::vector<char> cell_in(static_cast<std::size_t>(m), 0);
  std::vector<char> facet_in(static_cast<std::size_t>(4 * m), 0);
  const int workers = worker_count(m, index_t{1} << 14);
  parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    const CancelPoll cancel;
    for (index_t k = begin; k < end; ++k) {
      cancel.every(k - begin);
      const Cell c = cells[k];
      if (tr.is_infinite(c)) continue;
      cell_in[k] = compare(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                           c->vertex(3)->point(), alpha) != CGAL::POSITIVE;
    }
  });
  // Each finite facet once, from the cell of smaller number; it writes both
  // cells' slots (distinct bytes, so the workers do not race).
  parallel_for(m, workers, [&](int, index_t begin, index_t end) {
    const CancelPoll cancel;
    for (index_t k = begin; k < end; ++k) {
      cancel.every(k - begin);
      const Cell c = cells[k];
      for (int i = 0; i < 4; ++i) {
        const Cell nb = c->neighbor(i);
        const index_t kn = nb->info();
        if (kn < k || tr.is_infinite(c, i)) continue;
        bool in = cell_in[k] || cell_in[kn];
        if (!in)
          in = tr.is_Gabriel(c, i) &&
               compare(c->vertex((i + 1) & 3)->point(), c->vertex((i + 2) & 3)->point(),
                       c->vertex((i + 3) & 3)->point(), alpha) != CGAL::POSITIVE;
        facet_in[4 * k + i] = in;
        facet_in[4 * kn + nb->index(c)] = in;
      }
    }
  });

  std::vector<typename Tr::Edge> edges;
  edges.reserve(static_cast<std::size_t>(tr.number_of_vertices()) * 7);
  for (auto e : tr.finite_edges()) edges.push_back(e);
  const auto n_edges = static_cast<index_t>(edges.size());
  const int edge_workers = worker_count(n_edges, index_t{1} << 14);
  std::vector<std::vector<std::array<index_t, 2>>> kept(static_cast<std::size_t>(edge_workers));
  parallel_for(n_edges, edge_workers, [&](int w, index_t begin, index_t end) {
    const CancelPoll cancel;
    for (index_t k = begin; k < end; ++k) {
      cancel.every(k - begin);
      const auto& e = edges[k];
      const auto a = e.first->vertex(e.second), b = e.first->vertex(e.third);
      bool in = false;
      auto cc = tr.incident_cells(e), done = cc;
      do {
        const index_t number = cc->info();
        const int ia = cc->index(a), ib = cc->index(b);
        for (int j = 0; j < 4 && !in; ++j)
          if (j != ia && j != ib && facet_in[4 * number + j]) in = true;
      } while (!in && ++cc != done);
      if (!in)
        in = tr.is_Gabriel(e) && compare(a->point(), b->point(), alpha) != CGAL::POSITIVE;
      if (in) kept[w].push_back(sorted_row<2>({a->info(), b->info()}));
    }
  });

  SimplicialComplex out;
  std::vector<std::array<index_t, 2>> edge_rows;
  for (auto& part : kept) edge_rows.insert(edge_rows.end(), part.begin(), part.end());
  // Vertices: on a kept edge, or Gabriel with -r^2 <= 0 (every ball).
  std::vector<char> on_edge(static_cast<std::size_t>(n), 0);
  for (const auto& r : edge_rows) on_edge[r[0]] = on_edge[r[1]] = 1;
  for (auto v : tr.finite_vertex_handles())
    if (on_edge[v->info()] || (tr.is_Gabriel(v) && compare(v->point(), alpha) != CGAL::POSITIVE))
      out.vertices.push_back(v->info());
  std::sort(out.vertices.begin(), out.vertices.end());
  append_sorted(edge_rows, out.edges);

  std::vector<std::array<index_t, 3>> triangles;
  std::vector<std::array<index_t, 4>> tetrahedra;
  check_cancelled();
  for (index_t k = 0; k < m; ++k) {
    const Cell c = cells[k];
    if (cell_in[k])
      tetrahedra.push_back(sorted_row<4>({c->vertex(0)->info(), c->vertex(1)->info(),
                                          c->vertex(2)->info(), c->vertex(3)->info()}));
    for (int i = 0; i < 4; ++i) {
      if (!facet_in[4 * k + i] || c->neighbor(i)->info() < k) continue;
      triangles.push_back(sorted_row<3>({c->vertex((i + 1) & 3)->info(),
                                         c->vertex((i + 2) & 3)->info(),
                                         c->vertex((i + 3) & 3)->info()}));
    }
  }
  append_sorted(triangles, out.triangles);
  append_sorted(tetrahedra, out.tetrahedra);
  return {std::move(out), std::move(cells), std::move(cell_in), std::move(facet_in)};
}


}  // namespace shapequery::detail
