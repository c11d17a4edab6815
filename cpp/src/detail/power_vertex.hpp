// The power vertex of a tetrahedron of weighted points (the circumcentre when
// the weights are equal): Cramer's rule in double, or in quadruple precision
// for a nearly flat tetrahedron. Such cells are common where they matter: the
// poles of one sample lie on spheres through it, and the Delaunay cells of
// nearly cospherical samples are nearly flat; double arithmetic puts their
// centres far off (a ball that then contains samples).
#pragma once

#include <cmath>

namespace shapequery::detail {

/// Writes the power vertex of (p[i], w[i]) to out; w == nullptr means equal
/// weights. Returns false, writing nothing, when min_sine > 0 and
/// |det| <= min_sine |b| |c| |e| (edges from p[0]).
template <class Real>
bool power_vertex_as(const double* const p[4], const double* w, double* out, double min_sine) {
  Real a[3], r[3][3], rhs[3];
  for (int c = 0; c < 3; ++c) a[c] = p[0][c];
  for (int k = 0; k < 3; ++k) {
    Real len2 = 0;
    for (int c = 0; c < 3; ++c) {
      r[k][c] = Real(p[k + 1][c]) - a[c];
      len2 += r[k][c] * r[k][c];
    }
    rhs[k] = (w ? len2 - (Real(w[k + 1]) - Real(w[0])) : len2) / 2;
  }
  const Real m0 = r[1][1] * r[2][2] - r[1][2] * r[2][1];
  const Real m1 = r[1][2] * r[2][0] - r[1][0] * r[2][2];
  const Real m2 = r[1][0] * r[2][1] - r[1][1] * r[2][0];
  const Real det = r[0][0] * m0 + r[0][1] * m1 + r[0][2] * m2;
  if (min_sine > 0) {
    double l[3];
    for (int k = 0; k < 3; ++k)
      l[k] = std::sqrt(double(r[k][0] * r[k][0] + r[k][1] * r[k][1] + r[k][2] * r[k][2]));
    if (!(std::abs(double(det)) > min_sine * l[0] * l[1] * l[2])) return false;
  }
  // x = a + (rhs0 (c x e) + rhs1 (e x b) + rhs2 (b x c)) / det
  const Real ce[3] = {m0, m1, m2};
  const Real eb[3] = {r[2][1] * r[0][2] - r[2][2] * r[0][1], r[2][2] * r[0][0] - r[2][0] * r[0][2],
                      r[2][0] * r[0][1] - r[2][1] * r[0][0]};
  const Real bc[3] = {r[0][1] * r[1][2] - r[0][2] * r[1][1], r[0][2] * r[1][0] - r[0][0] * r[1][2],
                      r[0][0] * r[1][1] - r[0][1] * r[1][0]};
  for (int c = 0; c < 3; ++c)
    out[c] = double(a[c] + (rhs[0] * ce[c] + rhs[1] * eb[c] + rhs[2] * bc[c]) / det);
  return true;
}

/// The power vertex in double, or in quadruple precision for a nearly flat
/// cell (|det| < 1e-5 of the product of its edge lengths). A flat cell gives
/// non-finite coordinates.
inline void power_vertex(const double* const p[4], const double* w, double* out) {
#ifdef __SIZEOF_FLOAT128__
  if (!power_vertex_as<double>(p, w, out, 1e-5)) power_vertex_as<__float128>(p, w, out, 0.0);
#else
  if (!power_vertex_as<double>(p, w, out, 1e-5)) power_vertex_as<long double>(p, w, out, 0.0);
#endif
}

}  // namespace shapequery::detail
