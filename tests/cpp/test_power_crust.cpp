#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/power_crust.hpp"

using namespace shapequery;

namespace {

/// n samples on the unit sphere with hand-made poles: pole 0 is the unit ball
/// (every sample's inner pole), pole i + 1 the ball of radius 9 centred at
/// 10 s_i (outer, tangent to the sphere at s_i). The crust is then the
/// polytope of the tangent planes at the samples.
struct SpherePoles {
  std::vector<double> samples, centers, radii;
  std::vector<index_t> sample_poles;
  PolesView view() const {
    PolesView v;
    v.centers = centers.data();
    v.radii = radii.data();
    v.sample_poles = sample_poles.data();
    v.n_samples = static_cast<index_t>(samples.size() / 3);
    v.n_poles = static_cast<index_t>(radii.size());
    return v;
  }
  PointsView points() const {
    return points_view(samples.data(), static_cast<index_t>(samples.size() / 3));
  }
};

SpherePoles sphere_poles(index_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> z;
  SpherePoles p;
  p.centers = {0, 0, 0};
  p.radii = {1};
  for (index_t i = 0; i < n; ++i) {
    double x = z(g), y = z(g), w = z(g);
    const double r = std::sqrt(x * x + y * y + w * w);
    x /= r, y /= r, w /= r;
    p.samples.insert(p.samples.end(), {x, y, w});
    p.centers.insert(p.centers.end(), {10 * x, 10 * y, 10 * w});
    p.radii.push_back(9);
    p.sample_poles.insert(p.sample_poles.end(), {0, i + 1});
  }
  return p;
}

/// n samples of the unit sphere, each pushed inward by up to 1e-3 of the radius.
std::vector<double> noisy_sphere(index_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> z;
  std::uniform_real_distribution<double> u(0, 1e-3);
  std::vector<double> s;
  for (index_t i = 0; i < n; ++i) {
    double x = z(g), y = z(g), w = z(g);
    const double r = std::sqrt(x * x + y * y + w * w) / (1 + u(g));
    s.insert(s.end(), {x / r, y / r, w / r});
  }
  return s;
}

}  // namespace

TEST_CASE("power_crust: tangent-plane polytope of a sphere sample") {
  const SpherePoles p = sphere_poles(200, 3);
  const PowerCrust pc = power_crust(p.points(), p.view());
  REQUIRE(pc.labels.size() == 201);
  CHECK(pc.labels[0] == 1);
  for (std::size_t i = 1; i < pc.labels.size(); ++i) CHECK(pc.labels[i] == -1);
  CHECK(pc.n_unlabeled == 0);
  CHECK(pc.n_open_faces == 0);
  // One face per sample (its tangent plane), each separating pole 0 from it.
  const auto n_faces = static_cast<index_t>(pc.face_offsets.size()) - 1;
  CHECK(n_faces == 200);
  std::map<std::pair<index_t, index_t>, int> edges;  // directed edge -> uses
  for (index_t f = 0; f < n_faces; ++f) {
    CHECK(pc.face_poles(f, 0) == 0);
    const index_t outer = pc.face_poles(f, 1);
    const double* s = p.samples.data() + 3 * (outer - 1);
    const index_t b = pc.face_offsets[f], e = pc.face_offsets[f + 1];
    // Vertices on the tangent plane s . x = 1, outside the unit ball.
    for (index_t k = b; k < e; ++k) {
      const double* v = pc.vertices.row(pc.face_indices[k]);
      CHECK(s[0] * v[0] + s[1] * v[1] + s[2] * v[2] == Approx(1.0).epsilon(1e-9));
      ++edges[{pc.face_indices[k], pc.face_indices[k + 1 < e ? k + 1 : b]}];
    }
    // Counter-clockwise seen from outside: the polygon's normal is along s.
    const double* a = pc.vertices.row(pc.face_indices[b]);
    double nrm[3] = {0, 0, 0};
    for (index_t k = b + 1; k + 1 < e; ++k) {
      const double* u = pc.vertices.row(pc.face_indices[k]);
      const double* w = pc.vertices.row(pc.face_indices[k + 1]);
      const double d1[3] = {u[0] - a[0], u[1] - a[1], u[2] - a[2]};
      const double d2[3] = {w[0] - a[0], w[1] - a[1], w[2] - a[2]};
      nrm[0] += d1[1] * d2[2] - d1[2] * d2[1];
      nrm[1] += d1[2] * d2[0] - d1[0] * d2[2];
      nrm[2] += d1[0] * d2[1] - d1[1] * d2[0];
    }
    CHECK(nrm[0] * s[0] + nrm[1] * s[1] + nrm[2] * s[2] > 0);
  }
  // Closed and consistently oriented: every directed edge once, its reverse once.
  for (const auto& [edge, uses] : edges) {
    CHECK(uses == 1);
    CHECK(edges.count({edge.second, edge.first}) == 1);
  }
  // Euler characteristic of the polytope's surface: V - E + F = 2.
  const index_t n_vertices = pc.vertices.rows;
  CHECK(n_vertices - static_cast<index_t>(edges.size() / 2) + n_faces == 2);
  // The power shape: the one inner pole.
  CHECK(pc.power_shape.vertices == std::vector<index_t>{0});
  CHECK(pc.power_shape.euler_characteristic() == 1);
}

TEST_CASE("power_crust: fixed labels, labels only") {
  const SpherePoles p = sphere_poles(100, 4);
  std::vector<std::int8_t> labels(101, -1);
  labels[0] = 1;
  labels[5] = 0;
  const LabelsView fixed{labels.data(), 101};
  PowerCrustOptions o;
  const PowerCrust pc = power_crust(p.points(), p.view(), fixed, o);
  CHECK(pc.labels == labels);
  CHECK(pc.n_unlabeled == 1);
  CHECK(pc.confidence[5] == 0.0);
  CHECK(pc.face_offsets.size() == 100);  // 99 faces: none for the unlabeled pole
  o.crust = false;
  const PowerCrust only = power_crust(p.points(), p.view(), fixed, o);
  CHECK(only.face_offsets.size() == 1);
  CHECK(only.power_shape.vertices.empty());
}

TEST_CASE("power_crust: bad input") {
  SpherePoles p = sphere_poles(50, 5);
  p.sample_poles[7] = 51;
  CHECK_THROWS_AS(power_crust(p.points(), p.view()), InvalidInput);
  CHECK_THROWS_WITH(power_crust(p.points(), p.view()), Catch::Contains("sample_poles[3, 1]"));
  p.sample_poles[7] = 4;
  p.radii[2] = -1;
  CHECK_THROWS_WITH(power_crust(p.points(), p.view()), Catch::Contains("poles.radii[2]"));
  p.radii[2] = 9;
  std::vector<std::int8_t> labels(51, 2);
  CHECK_THROWS_WITH(power_crust(p.points(), p.view(), LabelsView{labels.data(), 51}),
                    Catch::Contains("labels[0]"));
  CHECK_THROWS_WITH(power_crust(p.points(), p.view(), LabelsView{labels.data(), 50}),
                    Catch::Contains("labels must have shape (51,): one entry per pole, got 50"));
  PowerCrustOptions o;
  o.deep_intersection = 1.0;
  CHECK_THROWS_AS(power_crust(p.points(), p.view(), o), InvalidInput);
  p.samples[0] = std::nan("");
  CHECK_THROWS_WITH(power_crust(p.points(), p.view()), Catch::Contains("samples[0]"));
}

TEST_CASE("power_crust: on shapequery::poles of a noisy sphere sample") {
  const index_t n = 1500;
  const std::vector<double> s = noisy_sphere(n, 6);
  const PointsView samples = points_view(s.data(), n);
  const Poles p = poles(samples);
  const PowerCrust pc = power_crust(samples, view(p));
  CHECK(pc.n_unlabeled == 0);
  CHECK(pc.n_open_faces == 0);
  // Labels: inner exactly for the poles inside the unit sphere.
  for (index_t i = 0; i < p.n_poles(); ++i) {
    const double* c = p.centers.row(i);
    const double r = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    CHECK(pc.labels[i] == (r < 1 ? 1 : -1));
  }
  // Closed: every undirected crust edge in exactly two faces, once each way.
  std::map<std::pair<index_t, index_t>, int> edges;
  const auto n_faces = static_cast<index_t>(pc.face_offsets.size()) - 1;
  for (index_t f = 0; f < n_faces; ++f) {
    const index_t b = pc.face_offsets[f], e = pc.face_offsets[f + 1];
    for (index_t k = b; k < e; ++k)
      ++edges[{pc.face_indices[k], pc.face_indices[k + 1 < e ? k + 1 : b]}];
  }
  for (const auto& [edge, uses] : edges) {
    CHECK(uses == 1);
    CHECK(edges.count({edge.second, edge.first}) == 1);
  }
  CHECK(pc.power_shape.euler_characteristic() == 1);
}

TEST_CASE("power_crust: a hidden pole takes the label opposite its sample's other pole") {
  SpherePoles p = sphere_poles(100, 7);
  // A 101st sample at s_0 whose inner pole, the ball (0.5 s_0, 0.45), lies in the
  // unit ball: it has no power cell.
  const double s0[3] = {p.samples[0], p.samples[1], p.samples[2]};
  p.samples.insert(p.samples.end(), s0, s0 + 3);
  p.centers.insert(p.centers.end(), {0.5 * s0[0], 0.5 * s0[1], 0.5 * s0[2]});
  p.radii.push_back(0.45);
  p.sample_poles.insert(p.sample_poles.end(), {101, 1});
  const PowerCrust pc = power_crust(p.points(), p.view());
  CHECK(pc.labels[101] == 1);
  CHECK(pc.n_unlabeled == 0);
  CHECK(pc.face_offsets.size() == 101);  // the hidden pole adds no face
  for (index_t v : pc.power_shape.vertices) CHECK(v != 101);
}

namespace {

/// Crust figures from its arrays alone: closed and oriented (every directed
/// edge once, its reverse once), V - E + F, the area (each face's vector area,
/// the faces being planar), the shortest edge and the faces with a repeated vertex.
struct CrustFigures {
  bool closed_oriented = true;
  index_t euler = 0, n_faces = 0, repeated = 0;
  double area = 0, shortest_edge = INFINITY;
};

CrustFigures crust_figures(const PowerCrust& pc) {
  CrustFigures out;
  std::map<std::pair<index_t, index_t>, int> edges;
  out.n_faces = static_cast<index_t>(pc.face_offsets.size()) - 1;
  for (index_t f = 0; f < out.n_faces; ++f) {
    const index_t b = pc.face_offsets[f], e = pc.face_offsets[f + 1];
    double n[3] = {0, 0, 0};
    std::vector<index_t> corners;
    for (index_t k = b; k < e; ++k) {
      const index_t u = pc.face_indices[k], v = pc.face_indices[k + 1 < e ? k + 1 : b];
      ++edges[{u, v}];
      corners.push_back(u);
      const double* x = pc.vertices.row(u);
      const double* y = pc.vertices.row(v);
      n[0] += x[1] * y[2] - x[2] * y[1];
      n[1] += x[2] * y[0] - x[0] * y[2];
      n[2] += x[0] * y[1] - x[1] * y[0];
      const double d[3] = {x[0] - y[0], x[1] - y[1], x[2] - y[2]};
      out.shortest_edge =
          std::min(out.shortest_edge, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
    std::sort(corners.begin(), corners.end());
    out.repeated += std::adjacent_find(corners.begin(), corners.end()) != corners.end();
    out.area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  for (const auto& [edge, uses] : edges)
    out.closed_oriented =
        out.closed_oriented && uses == 1 && edges.count({edge.second, edge.first}) == 1;
  out.euler = pc.vertices.rows - static_cast<index_t>(edges.size() / 2) + out.n_faces;
  return out;
}

}  // namespace

TEST_CASE("power_crust: merge_degenerate merges the coincident power vertices") {
  const index_t n = 3000;
  const std::vector<double> s = noisy_sphere(n, 8);
  const PointsView samples = points_view(s.data(), n);
  const Poles p = poles(samples);
  PowerCrustOptions o;
  o.merge_degenerate = false;
  const PowerCrust raw = power_crust(samples, view(p), o);
  const PowerCrust merged = power_crust(samples, view(p));  // on by default
  const CrustFigures a = crust_figures(raw), b = crust_figures(merged);
  // The diagonal of the samples' box is at most 2 (1 + 1e-3) * sqrt(3).
  const double tol = kCrustMergeTolerance * 2 * std::sqrt(3.0);
  CHECK(a.shortest_edge < 1e-3 * tol);   // the degenerate cells are there
  CHECK(b.shortest_edge > tol / 4);       // and merged (the box is at least half as wide)
  CHECK(b.repeated == 0);
  CHECK(b.n_faces < a.n_faces);
  CHECK(merged.vertices.rows < raw.vertices.rows);
  // Both closed, oriented spheres (V - E + F = 2) of the same area: merging moves
  // vertices by rounding-sized amounts.
  CHECK(a.closed_oriented);
  CHECK(b.closed_oriented);
  CHECK(a.euler == 2);
  CHECK(b.euler == 2);
  CHECK(b.area == Approx(a.area).epsilon(1e-9));
  CHECK(a.area == Approx(4 * M_PI).epsilon(0.02));
  CHECK(merged.face_poles.rows == b.n_faces);
  CHECK(merged.labels == raw.labels);
}
