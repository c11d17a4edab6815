#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "shapequery/error.hpp"
#include "shapequery/poles.hpp"

using namespace shapequery;

namespace {

/// n points on a torus (R = 1, r = 0.35), angles uniform (not area-uniform);
/// their outward normals in `normals` if given.
std::vector<double> torus(index_t n, unsigned seed, std::vector<double>* normals = nullptr) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 2 * M_PI);
  std::vector<double> p;
  for (index_t i = 0; i < n; ++i) {
    const double a = u(g), b = u(g);
    p.insert(p.end(), {(1 + 0.35 * std::cos(b)) * std::cos(a), (1 + 0.35 * std::cos(b)) * std::sin(a),
                       0.35 * std::sin(b)});
    if (normals) normals->insert(normals->end(), {std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)});
  }
  return p;
}

double dist(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST_CASE("poles: empty polar balls, radii are distances, poles on opposite sides") {
  const index_t n = 3000;
  std::vector<double> normal;
  const auto s = torus(n, 3, &normal);
  const Poles p = poles(points_view(s.data(), n), {1});
  REQUIRE(p.n_samples == n);
  REQUIRE(p.sample_poles.rows == n);
  REQUIRE(p.centers.rows == p.n_poles());
  for (index_t i = 0; i < n; ++i) {
    const double* x = s.data() + 3 * i;
    const index_t a = p.sample_poles(i, 0), b = p.sample_poles(i, 1);
    REQUIRE(a >= 0);
    REQUIRE(b >= 0);
    CHECK(a != b);
    CHECK(dist(p.centers.row(a), x) == Approx(p.radii[a]).epsilon(1e-9));
    CHECK(dist(p.centers.row(b), x) == Approx(p.radii[b]).epsilon(1e-9));
    CHECK(p.radii[a] >= p.radii[b]);
    double dot = 0;
    for (int c = 0; c < 3; ++c) dot += (p.centers(a, c) - x[c]) * (p.centers(b, c) - x[c]);
    CHECK(dot < 0);
  }
  // no sample strictly inside any polar ball (brute force)
  index_t inside = 0;
  for (index_t j = 0; j < p.n_poles(); ++j)
    for (index_t i = 0; i < n; ++i)
      inside += dist(p.centers.row(j), s.data() + 3 * i) < p.radii[j] * (1 - 1e-9);
  CHECK(inside == 0);
  // the inner pole of each sample lies near the core circle, its radius near 0.35
  for (index_t i = 0; i < n; ++i) {
    const index_t b = p.sample_poles(i, 1), a = p.sample_poles(i, 0);
    const double* x = s.data() + 3 * i;
    double side = 0;
    for (int k = 0; k < 3; ++k) side += (p.centers(a, k) - x[k]) * normal[3 * i + k];
    const index_t inner = side < 0 ? a : b;
    const double* c = p.centers.row(inner);
    CHECK(std::hypot(std::hypot(c[0], c[1]) - 1, c[2]) < 0.05);
    CHECK(p.from_box[inner] == 0);
  }
}

TEST_CASE("poles: bad input") {
  std::vector<double> s = torus(20, 1);
  CHECK_THROWS_AS(poles(points_view(s.data(), 4)), InvalidInput);
  std::vector<double> d = s;
  for (int c = 0; c < 3; ++c) d[3 * 9 + c] = d[3 * 2 + c];
  CHECK_THROWS_WITH(poles(points_view(d.data(), 20)),
                    Catch::StartsWith("points[2] and points[9] are equal"));
  std::vector<double> flat = s;
  for (index_t i = 0; i < 20; ++i) flat[3 * i + 2] = 0;
  CHECK_THROWS_AS(poles(points_view(flat.data(), 20)), DegenerateInput);
  CHECK_THROWS_WITH(poles(points_view(flat.data(), 20)), Catch::Contains("(coplanar)"));
  d = s;
  d[7] = std::nan("");
  CHECK_THROWS_WITH(poles(points_view(d.data(), 20)), Catch::StartsWith("points[2] is not finite"));
  CHECK_THROWS_AS(poles(points_view(s.data(), 20), {0, 0.5}), InvalidInput);
}
