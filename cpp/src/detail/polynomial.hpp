// Real polynomials of low degree, as the exact oriented bounding box needs
// them (detail/obb_exact.cpp): products, derivatives, evaluation, real roots
// on an interval and a quick test that excludes a root. Private to the library.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>

namespace shapequery::detail {

// A polynomial of degree <= 8, coefficients lowest degree first.
struct Polynomial {
  std::array<double, 9> c{};
  int n = 0;  // number of coefficients
  Polynomial() = default;
  Polynomial(std::initializer_list<double> v) : n(static_cast<int>(v.size())) {
    std::copy(v.begin(), v.end(), c.begin());
  }
  std::size_t size() const { return static_cast<std::size_t>(n); }
  double operator[](std::size_t i) const { return c[i]; }
};

inline Polynomial product(const Polynomial& a, const Polynomial& b) {
  Polynomial r;
  r.n = a.n + b.n - 1;
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < b.n; ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}
inline Polynomial add_scaled(Polynomial a, const Polynomial& b, double s = 1) {
  for (int i = a.n; i < b.n; ++i) a.c[i] = 0;
  a.n = std::max(a.n, b.n);
  for (int i = 0; i < b.n; ++i) a.c[i] += s * b.c[i];
  return a;
}
inline Polynomial derivative(const Polynomial& a) {
  if (a.n <= 1) return {0.0};
  Polynomial d;
  d.n = a.n - 1;
  for (int i = 1; i < a.n; ++i) d.c[i - 1] = double(i) * a.c[i];
  return d;
}
inline double evaluate(const Polynomial& a, double x) {
  double r = 0;
  for (int i = a.n; i-- > 0;) r = r * x + a.c[i];
  return r;
}

// Up to 10 numbers: the real roots of a polynomial of degree <= 8 and the two
// ends of their interval.
struct RealRoots {
  std::array<double, 10> x{};
  int n = 0;
  void push_back(double v) { if (n < 10) x[n++] = v; }
};

// Real roots of p in (lo, hi): roots of p' split it into monotone pieces, each
// bisected where p changes sign.
inline void real_roots(Polynomial p, double lo, double hi, RealRoots& out) {
  double mag = 0;
  for (int i = 0; i < p.n; ++i) mag = std::max(mag, std::abs(p.c[i]));
  while (p.n > 1 && std::abs(p.c[p.n - 1]) <= 1e-14 * mag) --p.n;
  if (p.n <= 1) return;
  if (p.n == 2) {
    const double r = -p.c[0] / p.c[1];
    if (r > lo && r < hi) out.push_back(r);
    return;
  }
  RealRoots cuts;
  cuts.push_back(lo);
  real_roots(derivative(p), lo, hi, cuts);
  cuts.push_back(hi);
  for (int k = 0; k + 1 < cuts.n; ++k) {
    double a = cuts.x[k], b = cuts.x[k + 1];
    double fa = evaluate(p, a), fb = evaluate(p, b);
    if (fa == 0) {
      if (a > lo) out.push_back(a);
      continue;
    }
    if ((fa < 0) == (fb < 0) || fb == 0) continue;
    for (int it = 0; it < 60 && b - a > 1e-12 * (hi - lo); ++it) {
      const double m = 0.5 * (a + b);
      if (m <= a || m >= b) break;
      const double fm = evaluate(p, m);
      if ((fm < 0) == (fa < 0)) a = m, fa = fm;
      else b = m;
    }
    out.push_back(0.5 * (a + b));
  }
}

// The smallest root of the quadratic g (c0 + c1 x + c2 x^2) in (lo, hi), else hi.
inline double first_root_of_quadratic(const Polynomial& g, double lo, double hi) {
  const double a = g.c[2], b = g.c[1], c = g.c[0];
  const double mag = std::max({std::abs(a), std::abs(b), std::abs(c)});
  double r1 = HUGE_VAL, r2 = HUGE_VAL;
  if (std::abs(a) <= 1e-14 * mag) {
    if (b != 0) r1 = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return hi;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    r1 = q / a;
    if (q != 0) r2 = c / q;
  }
  double best = hi;
  if (r1 > lo && r1 < best) best = r1;
  if (r2 > lo && r2 < best) best = r2;
  return best;
}

// False when p has no root in [lo, hi]: all Bernstein coefficients of p on the
// interval have one strict sign.
inline bool may_vanish(const Polynomial& p, double lo, double hi) {
  const int n = p.n;
  if (n <= 1) return false;
  // Taylor shift to lo, scale to [0, 1]
  std::array<double, 9> q = p.c;
  for (int i = 0; i < n; ++i)
    for (int j = n - 2; j >= i; --j) q[j] += lo * q[j + 1];
  const double h = hi - lo;
  double s = 1;
  for (int i = 0; i < n; ++i) q[i] *= s, s *= h;
  const int deg = n - 1;
  // Bernstein coefficients b_k = sum_{i <= k} C(k, i) / C(deg, i) q_i
  static const auto binom = [] {
    std::array<std::array<double, 9>, 9> c{};
    for (int a = 0; a < 9; ++a) {
      c[a][0] = 1;
      for (int b = 1; b <= a; ++b) c[a][b] = c[a - 1][b - 1] + (b <= a - 1 ? c[a - 1][b] : 0);
    }
    return c;
  }();
  int sign = 0;
  double mag = 0;
  for (int i = 0; i < n; ++i) mag = std::max(mag, std::abs(q[i]));
  for (int k = 0; k <= deg; ++k) {
    double b = 0;
    for (int i = 0; i <= k; ++i) b += binom[k][i] / binom[deg][i] * q[i];
    if (std::abs(b) <= 1e-12 * mag) return true;
    const int sb = b > 0 ? 1 : -1;
    if (sign == 0) sign = sb;
    else if (sb != sign) return true;
  }
  return false;
}

}  // namespace shapequery::detail
