// atan2 over arrays: the corner angles of every triangle mesh go through here.
#pragma once

namespace shapequery::detail {

/// out[i] = atan2(y[i], x[i]) for i < n. With glibc's vector maths library
/// (libmvec, glibc >= 2.35 on x86-64) four or two at a time, within 4 ulp of
/// the scalar result and several times faster (AVX2 chosen at run time);
/// otherwise std::atan2.
void atan2_batch(const double* y, const double* x, double* out, int n);

}  // namespace shapequery::detail
