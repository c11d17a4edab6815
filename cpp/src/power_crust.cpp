// The power crust, worked on CGAL's regular triangulation of the poles
// directly: labels, crust and power shape come from the one triangulation,
// with no copy of its cells (an earlier version on the arrays of the public
// power_diagram() needed ~25 % more memory, for the ridges of every edge).
#include "shapequery/power_crust.hpp"

#include "detail/power_vertex.hpp"
#include "detail/regular_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "shapequery/error.hpp"

namespace shapequery {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void check_input(const PointsView& samples, const PolesView& poles, const LabelsView* labels,
                 const PowerCrustOptions& options) {
  check_points(samples, "samples");
  if (samples.dim != 3) throw InvalidInput("samples must have shape (n, 3)");
  if (poles.n_samples != samples.n)
    throw InvalidInput("poles are of " + std::to_string(poles.n_samples) + " samples, got " +
                       std::to_string(samples.n) + " samples");
  if (poles.n_poles < 0 || (poles.n_poles > 0 && (!poles.centers || !poles.radii)) ||
      (samples.n > 0 && !poles.sample_poles))
    throw InvalidInput("poles: missing arrays");
  for (index_t i = 0; i < poles.n_poles; ++i) {
    const double* c = poles.centers + 3 * i;
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      throw InvalidInput("poles.centers[" + std::to_string(i) + "] is not finite");
  }
  check_radii(poles.radii, poles.n_poles, "poles.radii");
  for (index_t k = 0; k < 2 * samples.n; ++k) {
    const index_t p = poles.sample_poles[k];
    if (p < 0 || p >= poles.n_poles)
      throw InvalidInput("poles.sample_poles[" + std::to_string(k / 2) + ", " +
                         std::to_string(k % 2) + "] = " + std::to_string(p) +
                         " is out of range [0, " + std::to_string(poles.n_poles) + ")");
  }
  if (labels) {
    check_length("labels", poles.n_poles, "pole", labels->n);
    if (poles.n_poles > 0 && !labels->data) throw InvalidInput("labels: null pointer");
    for (index_t i = 0; i < poles.n_poles; ++i)
      if ((*labels)[i] < -1 || (*labels)[i] > 1)
        throw InvalidInput("labels[" + std::to_string(i) + "] must be -1, 0 or 1, got " +
                           std::to_string(int((*labels)[i])));
  }
  if (!(options.deep_intersection >= -1 && options.deep_intersection < 1))
    throw InvalidInput("deep_intersection must be in [-1, 1), got " +
                       number(options.deep_intersection));
  if (!(options.box_margin >= 0) || !std::isfinite(options.box_margin))
    throw InvalidInput("box_margin must be finite and >= 0, got " + number(options.box_margin));
}

/// The samples' bounding box (n >= 1).
void bounding_box(const PointsView& samples, double lo[3], double hi[3]) {
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = samples.row(0)[c];
  for (index_t s = 1; s < samples.n; ++s)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], samples.row(s)[c]);
      hi[c] = std::max(hi[c], samples.row(s)[c]);
    }
}

double diagonal(const double lo[3], const double hi[3]) {
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// CGAL's cell circulator about edge (c, i, j) turns counter-clockwise about
/// the direction from vertex i to vertex j (the Catch2 tangent-plane test
/// checks the crust's orientation, so a change would show).
constexpr bool kRingTurnsForward = true;

/// Adjacency in CSR form with one weight per directed entry.
struct Graph {
  std::vector<index_t> offsets, targets;
  std::vector<double> weights;

  /// From undirected (a, b, w) triples, both directions.
  static Graph from_edges(index_t n, const std::vector<index_t>& ends,
                          const std::vector<double>& w) {
    Graph g;
    g.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
    for (index_t e : ends) ++g.offsets[e + 1];
    for (index_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
    g.targets.resize(ends.size());
    g.weights.resize(ends.size());
    std::vector<index_t> fill(g.offsets.begin(), g.offsets.end() - 1);
    for (std::size_t e = 0; e < w.size(); ++e) {
      const index_t a = ends[2 * e], b = ends[2 * e + 1];
      g.targets[fill[a]] = b;
      g.weights[fill[a]++] = w[e];
      g.targets[fill[b]] = a;
      g.weights[fill[b]++] = w[e];
    }
    return g;
  }
};

/// The priority-queue propagation over compact pole indices (0..k).
/// `seed_out[i]`: starts outer with confidence 1.
void propagate(const Graph& same, const Graph& opposite, const std::vector<char>& seed_out,
               double deep, std::vector<std::int8_t>& label, std::vector<double>& confidence) {
  const auto k = static_cast<index_t>(seed_out.size());
  std::vector<double> in(static_cast<std::size_t>(k), 0.0), out(in), key(in);
  label.assign(static_cast<std::size_t>(k), 0);
  confidence.assign(static_cast<std::size_t>(k), 0.0);
  std::vector<char> done(static_cast<std::size_t>(k), 0);
  // One-sided evidence first (its strength), then mixed evidence by its
  // margin, after every one-sided pole.
  const auto priority = [&](index_t p) {
    if (in[p] == 0) return out[p];
    if (out[p] == 0) return in[p];
    return std::abs(in[p] - out[p]) - 1;
  };
  std::priority_queue<std::pair<double, index_t>> heap;
  for (index_t p = 0; p < k; ++p)
    if (seed_out[p]) {
      out[p] = 1;
      key[p] = 1;
      heap.push({1.0, p});
    }
  const auto offer = [&](index_t q, bool inner, double value) {
    if (done[q] || !(value > 0)) return;
    double& slot = inner ? in[q] : out[q];
    if (value <= slot) return;
    slot = value;
    key[q] = priority(q);
    heap.push({key[q], q});  // older entries of q go stale
  };
  const detail::CancelPoll cancel;
  for (std::size_t pops = 0; !heap.empty(); ++pops) {
    cancel.every<4096>(pops);
    const auto [pri, p] = heap.top();
    heap.pop();
    if (done[p] || pri != key[p]) continue;
    done[p] = 1;
    if (in[p] == out[p]) continue;  // no side preferred: stays unlabeled
    const bool inner = in[p] > out[p];
    label[p] = inner ? 1 : -1;
    confidence[p] = std::abs(in[p] - out[p]);
    const double value = std::max(in[p], out[p]);
    for (index_t e = same.offsets[p]; e < same.offsets[p + 1]; ++e)
      if (same.weights[e] > deep) offer(same.targets[e], inner, value * same.weights[e]);
    for (index_t e = opposite.offsets[p]; e < opposite.offsets[p + 1]; ++e)
      offer(opposite.targets[e], !inner, value * opposite.weights[e]);
  }
}

/// `loop` rotated to start at its smallest vertex, reversed first if asked.
void canonical_loop(const index_t* first, std::size_t count, bool reverse,
                    std::vector<index_t>& out) {
  out.assign(first, first + count);
  if (reverse) std::reverse(out.begin(), out.end());
  std::rotate(out.begin(), std::min_element(out.begin(), out.end()), out.end());
}

std::uint64_t loop_hash(const std::vector<index_t>& loop) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the indices
  for (const index_t v : loop) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
  return h;
}

/// Merges the crust vertices joined by an edge no longer than `tol` (union-find
/// along the faces' edges, each class kept at its smallest index's position),
/// removes the repeats this leaves in a face and splits a face that then passes
/// a vertex twice into its loops; loops of fewer than three vertices (the
/// faces dual to a degenerate power vertex or edge) are dropped, and so are two
/// loops over the same vertices in opposite orders (a pocket flattened to no
/// volume, which would leave their edges in four faces).
void merge_coincident_vertices(PowerCrust& out, double tol) {
  const index_t nv = out.vertices.rows;
  const auto n_faces = static_cast<index_t>(out.face_offsets.size()) - 1;
  std::vector<index_t> parent(static_cast<std::size_t>(nv));
  for (index_t v = 0; v < nv; ++v) parent[v] = v;
  std::vector<char> merged(static_cast<std::size_t>(nv), 0);
  const auto find = [&](index_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const double tol2 = tol * tol;
  for (index_t f = 0; f < n_faces; ++f) {
    const index_t b = out.face_offsets[f], e = out.face_offsets[f + 1];
    for (index_t q = b; q < e; ++q) {
      const index_t u = out.face_indices[q], v = out.face_indices[q + 1 < e ? q + 1 : b];
      const double* x = out.vertices.row(u);
      const double* y = out.vertices.row(v);
      double d2 = 0;
      for (int c = 0; c < 3; ++c) d2 += (x[c] - y[c]) * (x[c] - y[c]);
      if (!(d2 <= tol2)) continue;
      const index_t ru = find(u), rv = find(v);
      if (ru != rv) parent[std::max(ru, rv)] = std::min(ru, rv);
      merged[std::min(ru, rv)] = 1;
    }
  }
  // The faces over the classes' representatives, split into simple loops.
  std::vector<index_t> offsets{0}, indices, loop, source;  // source: the loop's face
  std::vector<index_t> on_loop(static_cast<std::size_t>(nv), -1);  // position in loop
  const auto emit = [&](const index_t* first, std::size_t count, index_t f) {
    if (count < 3) return;
    indices.insert(indices.end(), first, first + count);
    offsets.push_back(static_cast<index_t>(indices.size()));
    source.push_back(f);
  };
  for (index_t f = 0; f < n_faces; ++f) {
    const index_t b = out.face_offsets[f], e = out.face_offsets[f + 1];
    // Walk the face; a vertex met again closes the loop since its first
    // visit, which leaves the walk (a face seen as a chain of simple loops).
    loop.clear();
    for (index_t q = b; q < e; ++q) {
      const index_t v = find(out.face_indices[q]);
      if (on_loop[v] < 0) {
        on_loop[v] = static_cast<index_t>(loop.size());
        loop.push_back(v);
        continue;
      }
      const auto at = static_cast<std::size_t>(on_loop[v]);
      emit(loop.data() + at, loop.size() - at, f);
      for (std::size_t i = at + 1; i < loop.size(); ++i) on_loop[loop[i]] = -1;
      loop.resize(at + 1);
    }
    emit(loop.data(), loop.size(), f);
    for (const index_t v : loop) on_loop[v] = -1;
  }
  // Opposite pairs: only loops through a merged vertex can form one (the crust
  // before the merge is a closed manifold).
  const auto n_loops = static_cast<index_t>(source.size());
  std::vector<char> keep(static_cast<std::size_t>(n_loops), 1);
  std::unordered_multimap<std::uint64_t, index_t> open_loops;
  std::vector<index_t> key, other;
  for (index_t l = 0; l < n_loops; ++l) {
    const index_t* first = indices.data() + offsets[l];
    const auto count = static_cast<std::size_t>(offsets[l + 1] - offsets[l]);
    if (std::none_of(first, first + count, [&](index_t v) { return merged[v] != 0; })) continue;
    canonical_loop(first, count, true, key);
    bool paired = false;
    const auto range = open_loops.equal_range(loop_hash(key));
    for (auto it = range.first; it != range.second; ++it) {
      const index_t g = it->second;
      canonical_loop(indices.data() + offsets[g],
                     static_cast<std::size_t>(offsets[g + 1] - offsets[g]), false, other);
      if (other != key) continue;
      keep[l] = keep[g] = 0;
      open_loops.erase(it);
      paired = true;
      break;
    }
    if (paired) continue;
    canonical_loop(first, count, false, key);
    open_loops.emplace(loop_hash(key), l);
  }
  // The kept loops over the vertices they use, numbered in index order.
  std::vector<index_t> renumber(static_cast<std::size_t>(nv), -1);
  for (index_t l = 0; l < n_loops; ++l)
    if (keep[l])
      for (index_t q = offsets[l]; q < offsets[l + 1]; ++q) renumber[indices[q]] = 0;
  Matrix<double, 3> vertices;
  for (index_t v = 0; v < nv; ++v)
    if (renumber[v] == 0) {
      renumber[v] = vertices.rows;
      const double* x = out.vertices.row(v);
      vertices.push_row({x[0], x[1], x[2]});
    }
  std::vector<index_t> face_offsets{0}, face_indices;
  Matrix<index_t, 2> face_poles;
  for (index_t l = 0; l < n_loops; ++l) {
    if (!keep[l]) continue;
    for (index_t q = offsets[l]; q < offsets[l + 1]; ++q)
      face_indices.push_back(renumber[indices[q]]);
    face_offsets.push_back(static_cast<index_t>(face_indices.size()));
    face_poles.push_row({out.face_poles(source[l], 0), out.face_poles(source[l], 1)});
  }
  out.vertices = std::move(vertices);
  out.face_offsets = std::move(face_offsets);
  out.face_indices = std::move(face_indices);
  out.face_poles = std::move(face_poles);
}

/// Labels, crust and power shape on the regular triangulation `tr` of the
/// compacted poles (vertex info = compact index).
template <class Tr>
PowerCrust crust_of(Tr& tr, const PointsView& samples, const PolesView& poles,
                    const LabelsView* labels, const PowerCrustOptions& options,
                    const std::vector<index_t>& compact,
                    const std::vector<index_t>& original, const std::vector<double>& centers,
                    const std::vector<double>& weights) {
  const index_t m = poles.n_poles, n = samples.n;
  const auto k = static_cast<index_t>(original.size());
  const PointsView pv = points_view(centers.data(), k, 3);
  if (tr.dimension() < 3)
    try {
      detail::fail_dimension(pv, tr.dimension(), static_cast<index_t>(tr.number_of_vertices()),
                             true);
    } catch (const DegenerateInput& e) {
      throw DegenerateInput(std::string("poles: ") + e.what());
    }
  // Representative of every compact pole: itself, its duplicate group's
  // smallest index (vertex infos are relabelled to it), or itself when hidden.
  const std::vector<index_t> vertex_map =
      detail::map_vertices(tr, tr.finite_vertex_handles(), pv, weights.data(),
                           static_cast<index_t>(tr.number_of_vertices()));
  std::vector<index_t> rep(static_cast<std::size_t>(k));
  for (index_t j = 0; j < k; ++j) rep[j] = vertex_map[j] >= 0 ? vertex_map[j] : j;
  // Cells numbered in container order, edges found vertex by vertex (each
  // with one cell that holds it): the same order in every run. CGAL's own
  // edge and facet iterators pick their representative cell by address.
  using Cell = typename Tr::Cell_handle;
  using Vertex = typename Tr::Vertex_handle;
  index_t n_cells = 0;
  for (auto c : tr.all_cell_handles()) c->info() = n_cells++;
  std::vector<index_t> edges;  // pairs of representatives
  std::vector<Cell> edge_cell;
  std::vector<std::pair<Vertex, Vertex>> edge_ends;
  {
    // The star of each vertex by a walk over the cells around it, marked in
    // our own array: CGAL's incident_cells on a concurrent triangulation takes
    // a slow thread-safe path.
    std::vector<index_t> mark(static_cast<std::size_t>(n_cells), -1);
    std::vector<Cell> stack;
    std::vector<Vertex> seen;
    index_t round = 0;
    const detail::CancelPoll cancel;
    for (auto va : tr.finite_vertex_handles()) {
      cancel.every(++round);
      seen.clear();
      stack.assign(1, va->cell());
      mark[va->cell()->info()] = round;
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        const int at = c->index(va);
        for (int i = 0; i < 4; ++i) {
          if (i == at) continue;
          const Cell nb = c->neighbor(i);  // across a facet that holds va
          if (mark[nb->info()] != round) {
            mark[nb->info()] = round;
            stack.push_back(nb);
          }
          const Vertex vb = c->vertex(i);
          if (tr.is_infinite(vb) || vb->info() <= va->info() ||
              std::find(seen.begin(), seen.end(), vb) != seen.end())
            continue;
          seen.push_back(vb);
          edges.push_back(va->info());
          edges.push_back(vb->info());
          edge_cell.push_back(c);
          edge_ends.emplace_back(va, vb);
        }
      }
    }
  }
  const auto n_edges = static_cast<index_t>(edges.size() / 2);

  std::vector<std::int8_t> label;
  std::vector<double> confidence;
  if (labels) {
    label.resize(static_cast<std::size_t>(k));
    confidence.resize(static_cast<std::size_t>(k));
    for (index_t j = 0; j < k; ++j) {
      label[j] = (*labels)[original[j]];
      confidence[j] = label[j] != 0 ? 1.0 : 0.0;
    }
  } else {
    std::vector<double> w_same(static_cast<std::size_t>(n_edges));
    for (index_t r = 0; r < n_edges; ++r) {
      const index_t a = edges[2 * r], b = edges[2 * r + 1];
      const double ra = std::sqrt(weights[a]), rb = std::sqrt(weights[b]);
      double d2 = 0;
      for (int c = 0; c < 3; ++c) d2 += (centers[3 * a + c] - centers[3 * b + c]) *
                                        (centers[3 * a + c] - centers[3 * b + c]);
      w_same[r] = ra > 0 && rb > 0
                      ? std::clamp((weights[a] + weights[b] - d2) / (2 * ra * rb), -1.0, 1.0)
                      : -1.0;
    }
    std::vector<index_t> opp_ends;
    std::vector<double> w_opp;
    opp_ends.reserve(static_cast<std::size_t>(2 * n));
    w_opp.reserve(static_cast<std::size_t>(n));
    for (index_t s = 0; s < n; ++s) {
      const index_t a = rep[compact[poles.sample_poles[2 * s]]];
      const index_t b = rep[compact[poles.sample_poles[2 * s + 1]]];
      if (a == b) continue;
      const double* x = samples.row(s);
      double u[3], v[3], uu = 0, vv = 0, uv = 0;
      for (int c = 0; c < 3; ++c) {
        u[c] = centers[3 * a + c] - x[c];
        v[c] = centers[3 * b + c] - x[c];
        uu += u[c] * u[c];
        vv += v[c] * v[c];
        uv += u[c] * v[c];
      }
      const double w = uu > 0 && vv > 0 ? -uv / std::sqrt(uu * vv) : 0.0;
      if (!(w > 0)) continue;
      opp_ends.push_back(a);
      opp_ends.push_back(b);
      w_opp.push_back(std::min(w, 1.0));
    }
    // Seeds: box poles, and poles outside the samples' box enlarged by the margin.
    double lo[3], hi[3];
    bounding_box(samples, lo, hi);
    const double diag = diagonal(lo, hi);
    std::vector<char> seed(static_cast<std::size_t>(k), 0);
    for (index_t j = 0; j < k; ++j) {
      if (rep[j] != j) continue;
      bool outside = poles.from_box && poles.from_box[original[j]];
      for (int c = 0; c < 3; ++c)
        outside = outside || centers[3 * j + c] < lo[c] - options.box_margin * diag ||
                  centers[3 * j + c] > hi[c] + options.box_margin * diag;
      seed[j] = outside;
    }
    propagate(Graph::from_edges(k, edges, w_same), Graph::from_edges(k, opp_ends, w_opp),
              seed, options.deep_intersection, label, confidence);
    // Merged duplicates take their representative's label.
    for (index_t j = 0; j < k; ++j)
      if (rep[j] != j) {
        label[j] = label[rep[j]];
        confidence[j] = confidence[rep[j]];
      }
    // Hidden poles still unlabeled: the opposite of their sample's other pole.
    for (index_t s = 0; s < n; ++s)
      for (int side = 0; side < 2; ++side) {
        const index_t a = compact[poles.sample_poles[2 * s + side]];
        const index_t b = compact[poles.sample_poles[2 * s + 1 - side]];
        if (vertex_map[a] < 0 && label[a] == 0 && label[b] != 0 && rep[b] != a) {
          label[a] = static_cast<std::int8_t>(-label[b]);
          confidence[a] = confidence[b];
        }
      }
  }

  PowerCrust out;
  out.labels.assign(static_cast<std::size_t>(m), 0);
  out.confidence.assign(static_cast<std::size_t>(m), 0.0);
  for (index_t j = 0; j < k; ++j) {
    out.labels[original[j]] = label[j];
    out.confidence[original[j]] = confidence[j];
  }
  out.n_unlabeled = static_cast<index_t>(std::count(out.labels.begin(), out.labels.end(), 0));
  if (!options.crust) return out;

  // The crust: the power-diagram faces dual to edges between an inner and an
  // outer pole, the cells around each edge in turn, oriented inner -> outer.
  std::vector<index_t> cell_vertex(static_cast<std::size_t>(n_cells), -1);
  std::vector<Cell> ring;
  const detail::CancelPoll cancel;
  for (index_t r = 0; r < n_edges; ++r) {
    cancel.every(r);
    const index_t a = edges[2 * r], b = edges[2 * r + 1];
    if (label[a] * label[b] != -1) continue;
    ring.clear();
    bool open = false;
    const Cell start = edge_cell[r];
    auto c = tr.incident_cells(start, start->index(edge_ends[r].first),
                               start->index(edge_ends[r].second)),
         done = c;
    do {
      const Cell h = c;
      if (tr.is_infinite(h)) open = true;
      ring.push_back(h);
    } while (++c != done);
    if (open) {
      ++out.n_open_faces;
      continue;
    }
    // The face must turn counter-clockwise about inner -> outer.
    const bool forward = (label[a] == 1) == kRingTurnsForward;
    const auto count = static_cast<index_t>(ring.size());
    for (index_t q = 0; q < count; ++q) {
      const Cell cell = ring[forward ? q : count - 1 - q];
      index_t& id = cell_vertex[cell->info()];
      if (id < 0) {
        id = out.vertices.rows;
        const double* p[4];
        double w[4];
        for (int i = 0; i < 4; ++i) {
          const index_t v = cell->vertex(i)->info();
          p[i] = centers.data() + 3 * v;
          w[i] = weights[v];
        }
        double x[3];
        detail::power_vertex(p, w, x);
        out.vertices.push_row({x[0], x[1], x[2]});
      }
      out.face_indices.push_back(id);
    }
    out.face_offsets.push_back(static_cast<index_t>(out.face_indices.size()));
    out.face_poles.push_row({original[label[a] == 1 ? a : b], original[label[a] == 1 ? b : a]});
  }
  if (options.merge_degenerate) {
    double lo[3], hi[3];
    bounding_box(samples, lo, hi);
    merge_coincident_vertices(out, kCrustMergeTolerance * diagonal(lo, hi));
  }

  // The power shape: simplices of the regular triangulation with inner vertices.
  detail::check_cancelled();
  SimplicialComplex& shape = out.power_shape;
  for (index_t j = 0; j < k; ++j)
    if (vertex_map[j] == j && label[j] == 1) shape.vertices.push_back(original[j]);
  for (index_t r = 0; r < n_edges; ++r) {
    const index_t a = edges[2 * r], b = edges[2 * r + 1];
    if (label[a] == 1 && label[b] == 1) {
      shape.edges.push_row({original[a], original[b]});
    }
  }
  for (auto c : tr.finite_cell_handles()) {
    index_t v[4];
    int inner = 0;
    for (int i = 0; i < 4; ++i) {
      v[i] = c->vertex(i)->info();
      inner += label[v[i]] == 1;
    }
    if (inner < 3) continue;
    if (inner == 4)
      shape.tetrahedra.push_row({original[v[0]], original[v[1]], original[v[2]], original[v[3]]});
    for (int i = 0; i < 4; ++i) {
      if (inner == 3 && label[v[i]] == 1) continue;  // the facet opposite i has an outer vertex
      const Cell nb = c->neighbor(i);
      if (!tr.is_infinite(nb) && nb->info() < c->info()) continue;  // listed from nb
      shape.triangles.push_row(
          {original[v[(i + 1) & 3]], original[v[(i + 2) & 3]], original[v[(i + 3) & 3]]});
    }
  }
  return out;
}

/// The power crust, with the labels propagated (null) or given.
PowerCrust crust(const PointsView& samples, const PolesView& poles, const LabelsView* labels,
                 const PowerCrustOptions& options) {
  check_input(samples, poles, labels, options);
  const index_t m = poles.n_poles, n = samples.n;
  if (n < 1) throw DegenerateInput("samples: need at least 1 sample, got 0");

  // The poles that are some sample's pole, compacted (their order kept).
  std::vector<index_t> compact(static_cast<std::size_t>(m), -1), original;
  for (index_t k = 0; k < 2 * n; ++k) compact[poles.sample_poles[k]] = 0;
  for (index_t i = 0; i < m; ++i)
    if (compact[i] == 0) {
      compact[i] = static_cast<index_t>(original.size());
      original.push_back(i);
    }
  const auto k = static_cast<index_t>(original.size());
  std::vector<double> centers(static_cast<std::size_t>(3 * k)), weights(static_cast<std::size_t>(k));
  for (index_t j = 0; j < k; ++j) {
    const index_t i = original[j];
    for (int c = 0; c < 3; ++c) centers[3 * j + c] = poles.centers[3 * i + c];
    weights[j] = poles.radii[i] * poles.radii[i];
  }

  const PointsView pv = points_view(centers.data(), k, 3);
  const int threads = detail::triangulation_threads(k, options.threads);
  return detail::with_triangulation_3<detail::Regular3, detail::Regular3Parallel>(
      pv, weights.data(), threads, [&](auto& tr) {
        return crust_of(tr, samples, poles, labels, options, compact, original, centers,
                        weights);
      });
}

}  // namespace

PowerCrust power_crust(const PointsView& samples, const PolesView& poles,
                       const PowerCrustOptions& options) {
  return crust(samples, poles, nullptr, options);
}

PowerCrust power_crust(const PointsView& samples, const PolesView& poles,
                       const LabelsView& labels, const PowerCrustOptions& options) {
  return crust(samples, poles, &labels, options);
}

}  // namespace shapequery
