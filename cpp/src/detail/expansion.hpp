// Floating-point expansion arithmetic and the adaptive orientation predicate of
// J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates" (Discrete Comput. Geom. 18, 1997), written afresh from the
// paper (his predicates.c is in the public domain). An expansion is an array of
// doubles, nonoverlapping and increasing in magnitude, whose exact sum is its value.
//
// Exact under IEEE 754 double arithmetic rounded to nearest, without overflow or
// underflow: orient3d_is_exact_for says when the inputs guarantee that. No CGAL
// here (tests include this header directly). Private to the library.
#pragma once

#include <cmath>

namespace shapequery::detail::expansion {

constexpr double epsilon = 0x1p-53;  // half an ulp of 1: the relative rounding error
constexpr double splitter = 0x1p27 + 1;  // splits a double into two 26-bit halves

// Error bounds of the stages of orient3d (the paper's section 4.3) and of
// orient2d: a stage's result is certain when it exceeds bound * permanent.
constexpr double result_bound = (3 + 8 * epsilon) * epsilon;
constexpr double orient3d_bound_a = (7 + 56 * epsilon) * epsilon;
constexpr double orient3d_bound_b = (3 + 28 * epsilon) * epsilon;
constexpr double orient3d_bound_c = (26 + 288 * epsilon) * epsilon * epsilon;

/// x + y == a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}

/// x + y == a + b exactly when |a| >= |b|.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

/// x + y == a - b exactly, x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x, av = x + bv;
  y = (a - av) + (bv - b);
}

/// The roundoff of x = fl(a - b): a - b == x + tail exactly.
inline double two_diff_tail(double a, double b, double x) {
  const double bv = a - x, av = x + bv;
  return (a - av) + (bv - b);
}

/// a == hi + lo with both halves of at most 26 significant bits (Dekker).
inline void split(double a, double& hi, double& lo) {
  const double c = splitter * a, big = c - a;
  hi = c - big;
  lo = a - hi;
}

/// x + y == a * b exactly, x = fl(a * b). Dekker's product, not fma: std::fma is
/// a library call unless the build targets FMA hardware.
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double e1 = x - ahi * bhi, e2 = e1 - alo * bhi, e3 = e2 - ahi * blo;
  y = alo * blo - e3;
}

/// x[0..3] (increasing) == (a1 + a0) - (b1 + b0) exactly: Shewchuk's Two_Two_Diff.
inline void two_two_diff(double a1, double a0, double b1, double b0, double x[4]) {
  double i, j, z;
  two_diff(a0, b0, i, x[0]);
  two_sum(a1, i, j, z);
  two_diff(z, b1, i, x[1]);
  two_sum(j, i, x[3], x[2]);
}

/// h = e + b (an expansion of elen components plus a double), zero components
/// removed. h needs room for elen + 1. Returns the length of h.
inline int grow_expansion_zeroelim(int elen, const double* e, double b, double* h) {
  int hindex = 0;
  double q = b;
  for (int i = 0; i < elen; ++i) {
    double qnew, hh;
    two_sum(q, e[i], qnew, hh);
    q = qnew;
    if (hh != 0) h[hindex++] = hh;
  }
  if (q != 0 || hindex == 0) h[hindex++] = q;
  return hindex;
}

/// h = e + f, zero components removed. h needs room for elen + flen.
inline int fast_expansion_sum_zeroelim(int elen, const double* e, int flen, const double* f,
                                       double* h) {
  int eindex = 0, findex = 0, hindex = 0;
  double enow = e[0], fnow = f[0], q, qnew, hh;
  if ((fnow > enow) == (fnow > -enow)) {
    q = enow;
    enow = ++eindex < elen ? e[eindex] : 0;
  } else {
    q = fnow;
    fnow = ++findex < flen ? f[findex] : 0;
  }
  if (eindex < elen && findex < flen) {
    if ((fnow > enow) == (fnow > -enow)) {
      fast_two_sum(enow, q, qnew, hh);
      enow = ++eindex < elen ? e[eindex] : 0;
    } else {
      fast_two_sum(fnow, q, qnew, hh);
      fnow = ++findex < flen ? f[findex] : 0;
    }
    q = qnew;
    if (hh != 0) h[hindex++] = hh;
    while (eindex < elen && findex < flen) {
      if ((fnow > enow) == (fnow > -enow)) {
        two_sum(q, enow, qnew, hh);
        enow = ++eindex < elen ? e[eindex] : 0;
      } else {
        two_sum(q, fnow, qnew, hh);
        fnow = ++findex < flen ? f[findex] : 0;
      }
      q = qnew;
      if (hh != 0) h[hindex++] = hh;
    }
  }
  while (eindex < elen) {
    two_sum(q, enow, qnew, hh);
    enow = ++eindex < elen ? e[eindex] : 0;
    q = qnew;
    if (hh != 0) h[hindex++] = hh;
  }
  while (findex < flen) {
    two_sum(q, fnow, qnew, hh);
    fnow = ++findex < flen ? f[findex] : 0;
    q = qnew;
    if (hh != 0) h[hindex++] = hh;
  }
  if (q != 0 || hindex == 0) h[hindex++] = q;
  return hindex;
}

/// h = b * e, zero components removed. h needs room for 2 * elen.
inline int scale_expansion_zeroelim(int elen, const double* e, double b, double* h) {
  double bhi, blo;
  split(b, bhi, blo);
  const auto product = [&](double a, double& x, double& y) {
    x = a * b;
    double ahi, alo;
    split(a, ahi, alo);
    const double e1 = x - ahi * bhi, e2 = e1 - alo * bhi, e3 = e2 - ahi * blo;
    y = alo * blo - e3;
  };
  double q, hh;
  product(e[0], q, hh);
  int hindex = 0;
  if (hh != 0) h[hindex++] = hh;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, sum;
    product(e[i], p1, p0);
    two_sum(q, p0, sum, hh);
    if (hh != 0) h[hindex++] = hh;
    fast_two_sum(p1, sum, q, hh);
    if (hh != 0) h[hindex++] = hh;
  }
  if (q != 0 || hindex == 0) h[hindex++] = q;
  return hindex;
}

/// h = e * f, zero components removed. h needs room for 2 * elen * flen;
/// scratch for 2 * elen * flen more.
inline int expansion_product(int elen, const double* e, int flen, const double* f, double* h,
                             double* scratch) {
  int hlen = scale_expansion_zeroelim(elen, e, f[0], h);
  for (int i = 1; i < flen; ++i) {
    double part[64];  // 2 * elen, elen <= 32 in this file
    const int plen = scale_expansion_zeroelim(elen, e, f[i], part);
    const int slen = fast_expansion_sum_zeroelim(hlen, h, plen, part, scratch);
    for (int k = 0; k < slen; ++k) h[k] = scratch[k];
    hlen = slen;
  }
  return hlen;
}

/// The sign of an expansion: that of its most significant (last) component.
inline int sign_of(int len, const double* e) {
  const double top = e[len - 1];
  return (top > 0) - (top < 0);
}

/// A double approximation of an expansion's value.
inline double estimate(int len, const double* e) {
  double q = e[0];
  for (int i = 1; i < len; ++i) q += e[i];
  return q;
}

/// orient3d's determinant, exactly, from the coordinate differences as
/// two-component expansions {tail, head}: the sign of
/// det [a - d; b - d; c - d] (rows).
inline int orient3d_exact_sign(const double* pa, const double* pb, const double* pc,
                               const double* pd) {
  double ad[3][2], bd[3][2], cd[3][2];
  for (int k = 0; k < 3; ++k) {
    two_diff(pa[k], pd[k], ad[k][1], ad[k][0]);
    two_diff(pb[k], pd[k], bd[k][1], bd[k][0]);
    two_diff(pc[k], pd[k], cd[k][1], cd[k][0]);
  }
  // Expansions are stored smallest first: {tail, head}, with a zero tail dropped.
  const auto compact = [](double x[2], int& len) {
    if (x[0] == 0) x[0] = x[1], len = 1;
    else len = 2;
  };
  int adl[3], bdl[3], cdl[3];
  for (int k = 0; k < 3; ++k) compact(ad[k], adl[k]), compact(bd[k], bdl[k]), compact(cd[k], cdl[k]);
  const auto minor = [&](const double* x0, int l0, const double* y1, int l1, const double* x1,
                         int m1, const double* y0, int m0, double* out) {
    // x0 * y1 - x1 * y0
    double p[8], q[8], scratch[8];
    const int plen = expansion_product(l0, x0, l1, y1, p, scratch);
    int qlen = expansion_product(m1, x1, m0, y0, q, scratch);
    for (int k = 0; k < qlen; ++k) q[k] = -q[k];
    return fast_expansion_sum_zeroelim(plen, p, qlen, q, out);
  };
  // det = adz (bdx cdy - cdx bdy) + bdz (cdx ady - adx cdy) + cdz (adx bdy - bdx ady)
  double bc[16], ca[16], ab[16];
  const int bclen = minor(bd[0], bdl[0], cd[1], cdl[1], cd[0], cdl[0], bd[1], bdl[1], bc);
  const int calen = minor(cd[0], cdl[0], ad[1], adl[1], ad[0], adl[0], cd[1], cdl[1], ca);
  const int ablen = minor(ad[0], adl[0], bd[1], bdl[1], bd[0], bdl[0], ad[1], adl[1], ab);
  double t1[64], t2[64], t3[64], s[64], sum12[128], total[192];
  const int t1len = expansion_product(bclen, bc, adl[2], ad[2], t1, s);
  const int t2len = expansion_product(calen, ca, bdl[2], bd[2], t2, s);
  const int t3len = expansion_product(ablen, ab, cdl[2], cd[2], t3, s);
  const int l12 = fast_expansion_sum_zeroelim(t1len, t1, t2len, t2, sum12);
  const int len = fast_expansion_sum_zeroelim(l12, sum12, t3len, t3, total);
  return sign_of(len, total);
}

/// Shewchuk's orient3d: positive when d lies below the plane through a, b, c
/// (a, b, c counter-clockwise seen from above), negative above, zero on it; the
/// sign is exact; the magnitude approximates six times the signed volume, except
/// after stage D (then +-1).
/// Stage A is a filter on the plain determinant; stages B and C evaluate it from
/// the exact products of the rounded differences, then with their roundoff
/// tails; stage D is exact.
inline double orient3d(const double* pa, const double* pb, const double* pc, const double* pd) {
  const double adx = pa[0] - pd[0], bdx = pb[0] - pd[0], cdx = pc[0] - pd[0];
  const double ady = pa[1] - pd[1], bdy = pb[1] - pd[1], cdy = pc[1] - pd[1];
  const double adz = pa[2] - pd[2], bdz = pb[2] - pd[2], cdz = pc[2] - pd[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  double bound = orient3d_bound_a * permanent;
  if (det > bound || -det > bound) return det;

  // Stage B: the exact determinant of the rounded differences.
  const auto minor = [](double x0, double y1, double x1, double y0, double out[4]) {
    double p1, p0, q1, q0;  // x0 y1 - x1 y0 as a 4-component expansion
    two_product(x0, y1, p1, p0);
    two_product(x1, y0, q1, q0);
    two_two_diff(p1, p0, q1, q0, out);
  };
  double bc[4], ca[4], ab[4];
  minor(bdx, cdy, cdx, bdy, bc);
  minor(cdx, ady, adx, cdy, ca);
  minor(adx, bdy, bdx, ady, ab);
  double adet[8], bdet[8], cdet[8], abdet[16], fin[24];
  const int alen = scale_expansion_zeroelim(4, bc, adz, adet);
  const int blen = scale_expansion_zeroelim(4, ca, bdz, bdet);
  const int clen = scale_expansion_zeroelim(4, ab, cdz, cdet);
  const int ablen = fast_expansion_sum_zeroelim(alen, adet, blen, bdet, abdet);
  const int finlen = fast_expansion_sum_zeroelim(ablen, abdet, clen, cdet, fin);
  det = estimate(finlen, fin);
  bound = orient3d_bound_b * permanent;
  if (det >= bound || -det >= bound) return det;

  const double adxt = two_diff_tail(pa[0], pd[0], adx), bdxt = two_diff_tail(pb[0], pd[0], bdx),
               cdxt = two_diff_tail(pc[0], pd[0], cdx), adyt = two_diff_tail(pa[1], pd[1], ady),
               bdyt = two_diff_tail(pb[1], pd[1], bdy), cdyt = two_diff_tail(pc[1], pd[1], cdy),
               adzt = two_diff_tail(pa[2], pd[2], adz), bdzt = two_diff_tail(pb[2], pd[2], bdz),
               cdzt = two_diff_tail(pc[2], pd[2], cdz);
  if (adxt == 0 && bdxt == 0 && cdxt == 0 && adyt == 0 && bdyt == 0 && cdyt == 0 && adzt == 0 &&
      bdzt == 0 && cdzt == 0)
    return det;  // the differences were exact: so is stage B

  // Stage C: the first-order effect of the tails.
  bound = orient3d_bound_c * permanent + result_bound * std::abs(det);
  det += (adz * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
          adzt * (bdx * cdy - bdy * cdx)) +
         (bdz * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
          bdzt * (cdx * ady - cdy * adx)) +
         (cdz * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
          cdzt * (adx * bdy - ady * bdx));
  if (det >= bound || -det >= bound) return det;

  // Stage D: exact.
  return static_cast<double>(orient3d_exact_sign(pa, pb, pc, pd));
}

/// True when orient3d is exact on points whose coordinates all lie in
/// [-max_abs, max_abs] and whose nonzero coordinates are at least min_abs in
/// magnitude: no product of up to three differences, nor its roundoff, can
/// underflow or overflow.
inline bool orient3d_is_exact_for(double min_abs, double max_abs) {
  return max_abs <= 0x1p200 && (min_abs >= 0x1p-200 || max_abs == 0);
}

}  // namespace shapequery::detail::expansion
