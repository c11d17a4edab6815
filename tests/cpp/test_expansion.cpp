// Shewchuk's adaptive orient3d (detail/expansion.hpp) against an exact integer
// oracle: every double is m 2^e, so scaled by 2^1100 it is an integer, and the
// determinant of the scaled differences (boost::multiprecision::cpp_int) has the
// sign of the true one. The inputs are nearly degenerate (every stage runs).
#include <boost/multiprecision/cpp_int.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

#include "detail/expansion.hpp"

namespace {

using boost::multiprecision::cpp_int;
namespace ex = shapequery::detail::expansion;

cpp_int scaled(double x) {  // x 2^1100, exactly
  int e = 0;
  const double m = std::frexp(x, &e);
  cpp_int r = static_cast<std::int64_t>(std::ldexp(m, 53));
  const int shift = e - 53 + 1100;
  REQUIRE(shift >= 0);
  return r << shift;
}

int exact_sign(const double* a, const double* b, const double* c, const double* d) {
  cpp_int A[3], B[3], C[3];
  for (int k = 0; k < 3; ++k) {
    const cpp_int dk = scaled(d[k]);
    A[k] = scaled(a[k]) - dk, B[k] = scaled(b[k]) - dk, C[k] = scaled(c[k]) - dk;
  }
  const cpp_int det = A[2] * (B[0] * C[1] - C[0] * B[1]) + B[2] * (C[0] * A[1] - A[0] * C[1]) +
                      C[2] * (A[0] * B[1] - B[0] * A[1]);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

int sign(double x) { return (x > 0) - (x < 0); }

// The plain double determinant: what the adaptive stages must correct.
double naive(const double* a, const double* b, const double* c, const double* d) {
  const double ax = a[0] - d[0], ay = a[1] - d[1], az = a[2] - d[2];
  const double bx = b[0] - d[0], by = b[1] - d[1], bz = b[2] - d[2];
  const double cx = c[0] - d[0], cy = c[1] - d[1], cz = c[2] - d[2];
  return az * (bx * cy - cx * by) + bz * (cx * ay - ax * cy) + cz * (ax * by - bx * ay);
}

// Four points of which the last lies on the plane of the first three, rounded to
// doubles, of scale 2^-20 to 2^20 about `offset`; `ulps` moves it off by that many
// ulps in one coordinate.
void near_plane(std::mt19937_64& rng, double offset, int ulps, double p[4][3]) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double scale = std::ldexp(1.0, static_cast<int>(rng() % 41) - 20);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) p[i][k] = offset + scale * u(rng);
  const double s = u(rng), t = u(rng);
  for (int k = 0; k < 3; ++k) p[3][k] = p[0][k] + s * (p[1][k] - p[0][k]) + t * (p[2][k] - p[0][k]);
  const int k = static_cast<int>(rng() % 3);
  for (int j = 0; j < std::abs(ulps); ++j) p[3][k] = std::nextafter(p[3][k], ulps > 0 ? HUGE_VAL : -HUGE_VAL);
}

}  // namespace

TEST_CASE("orient3d has the exact sign on nearly coplanar points", "[expansion]") {
  std::mt19937_64 rng(12);
  int naive_wrong = 0, positives = 0, negatives = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    double p[4][3];
    const double offset = trial % 3 == 0 ? 0.0 : trial % 3 == 1 ? 1e6 : -3.75;
    near_plane(rng, offset, static_cast<int>(rng() % 5) - 2, p);
    const int expected = exact_sign(p[0], p[1], p[2], p[3]);
    INFO("trial " << trial);
    REQUIRE(sign(ex::orient3d(p[0], p[1], p[2], p[3])) == expected);
    REQUIRE(ex::orient3d_exact_sign(p[0], p[1], p[2], p[3]) == expected);
    // an odd permutation flips the sign
    REQUIRE(sign(ex::orient3d(p[1], p[0], p[2], p[3])) == -expected);
    naive_wrong += sign(naive(p[0], p[1], p[2], p[3])) != expected;
    positives += expected > 0, negatives += expected < 0;
  }
  // hard inputs: the plain determinant gets many signs wrong; both sides occur
  CHECK(naive_wrong > 1000);
  CHECK(positives > 1000);
  CHECK(negatives > 1000);
}

TEST_CASE("orient3d is zero on exactly coplanar points and exact on integer grids",
          "[expansion]") {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::int64_t> coordinate(-(std::int64_t{1} << 26),
                                                         std::int64_t{1} << 26);
  for (int trial = 0; trial < 20000; ++trial) {
    double p[4][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = static_cast<double>(coordinate(rng));
    // d = a + b - c lies on the plane (exact: integers below 2^53)
    for (int k = 0; k < 3; ++k) p[3][k] = p[0][k] + p[1][k] - p[2][k];
    REQUIRE(ex::orient3d(p[0], p[1], p[2], p[3]) == 0);
    // one unit off in z: the determinant is the xy-area of the triangle's
    // parallelogram, an integer; its sign is the oracle's
    p[3][2] += 1;
    REQUIRE(sign(ex::orient3d(p[0], p[1], p[2], p[3])) == exact_sign(p[0], p[1], p[2], p[3]));
  }
}

TEST_CASE("expansion sums and products are exact", "[expansion]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = std::ldexp(u(rng), static_cast<int>(rng() % 60) - 30);
    const double b = std::ldexp(u(rng), static_cast<int>(rng() % 60) - 30);
    double x, y;
    ex::two_product(a, b, x, y);
    REQUIRE(scaled(x) + scaled(y) == (scaled(a) * scaled(b) >> 1100));
    ex::two_sum(a, b, x, y);
    REQUIRE(scaled(x) + scaled(y) == scaled(a) + scaled(b));
    const double e[2] = {y, x};  // an expansion, smallest first
    double h[4];
    const int len = ex::scale_expansion_zeroelim(2, e, a, h);
    cpp_int sum = 0;
    for (int i = 0; i < len; ++i) sum += scaled(h[i]);
    REQUIRE(sum == ((scaled(x) + scaled(y)) * scaled(a) >> 1100));
    for (int i = 1; i < len; ++i) REQUIRE(std::abs(h[i - 1]) < std::abs(h[i]));  // increasing
  }
}

TEST_CASE("orient3d is exact where only its last stage decides", "[expansion]") {
  // Points on the plane z = x with coordinates of unlike magnitudes: the
  // differences round (their tails are nonzero), the determinant is exactly zero
  // or, one ulp off the plane, tiny; neither its rounded nor its first-order
  // corrected value has a certain sign.
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  int off_plane = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    double p[4][3];
    for (int i = 0; i < 4; ++i) {
      const double scale = std::ldexp(1.0, static_cast<int>(rng() % 60) - 30);
      p[i][0] = scale * u(rng), p[i][1] = scale * u(rng), p[i][2] = p[i][0];
    }
    REQUIRE(ex::orient3d(p[0], p[1], p[2], p[3]) == 0);
    const int moved = static_cast<int>(rng() % 4);
    p[moved][2] = std::nextafter(p[moved][2], trial % 2 ? HUGE_VAL : -HUGE_VAL);
    const int expected = exact_sign(p[0], p[1], p[2], p[3]);
    REQUIRE(sign(ex::orient3d(p[0], p[1], p[2], p[3])) == expected);
    off_plane += expected != 0;
  }
  CHECK(off_plane > 10000);
}
