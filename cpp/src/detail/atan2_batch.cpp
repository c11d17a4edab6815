#include "detail/atan2_batch.hpp"

#include <cmath>

#if defined(SHAPEQUERY_HAVE_LIBMVEC)
#include <immintrin.h>
// glibc's vector variants of atan2 (x86-64 vector function ABI names).
extern "C" __m128d _ZGVbN2vv_atan2(__m128d, __m128d);
extern "C" __m256d _ZGVdN4vv_atan2(__m256d, __m256d);
#endif

namespace shapequery::detail {

#if defined(SHAPEQUERY_HAVE_LIBMVEC)
namespace {

__attribute__((target("avx2,fma"))) int atan2_avx2(const double* y, const double* x, double* out,
                                                 int n) {
  int i = 0;
  for (; i + 4 <= n; i += 4)
    _mm256_storeu_pd(out + i, _ZGVdN4vv_atan2(_mm256_loadu_pd(y + i), _mm256_loadu_pd(x + i)));
  return i;
}

int atan2_sse2(const double* y, const double* x, double* out, int n) {
  int i = 0;
  for (; i + 2 <= n; i += 2)
    _mm_storeu_pd(out + i, _ZGVbN2vv_atan2(_mm_loadu_pd(y + i), _mm_loadu_pd(x + i)));
  return i;
}

bool cpu_has_avx2() {
  // Read once; immutable afterwards.
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return avx2;
}

}  // namespace
#endif

void atan2_batch(const double* y, const double* x, double* out, int n) {
  int done = 0;
#if defined(SHAPEQUERY_HAVE_LIBMVEC)
  done = cpu_has_avx2() ? atan2_avx2(y, x, out, n) : atan2_sse2(y, x, out, n);
#endif
  for (int i = done; i < n; ++i) out[i] = std::atan2(y[i], x[i]);
}

}  // namespace shapequery::detail
