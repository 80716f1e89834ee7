#include "vector_sincos.h"

#include <algorithm>
#include <cmath>

#include <sleef.h>

namespace frictune::internal {

void SinCos(const double* phase, Eigen::Index n, double* sine, double* cosine) {
  // One vector of angles: SLEEF's dispatcher picks the best implementation for the
  // running CPU among those of this vector width.
#if defined(__AVX512F__)
  constexpr Eigen::Index kLanes = 8;
  const auto sincos = [](const double* x, double* s, double* c) {
    const Sleef___m512d_2 r = Sleef_sincosd8_u10(_mm512_loadu_pd(x));
    _mm512_storeu_pd(s, r.x);
    _mm512_storeu_pd(c, r.y);
  };
#elif defined(__AVX__)
  constexpr Eigen::Index kLanes = 4;
  const auto sincos = [](const double* x, double* s, double* c) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10(_mm256_loadu_pd(x));
    _mm256_storeu_pd(s, r.x);
    _mm256_storeu_pd(c, r.y);
  };
#elif defined(__SSE2__)
  constexpr Eigen::Index kLanes = 2;
  const auto sincos = [](const double* x, double* s, double* c) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(x));
    _mm_storeu_pd(s, r.x);
    _mm_storeu_pd(c, r.y);
  };
#else
  // Not x86: the C library's, a row at a time.
  constexpr Eigen::Index kLanes = 1;
  const auto sincos = [](const double* x, double* s, double* c) {
    *s = std::sin(*x);
    *c = std::cos(*x);
  };
#endif
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes) sincos(phase + i, sine + i, cosine + i);
  if (i < n) {
    double x[kLanes] = {}, s[kLanes], c[kLanes];
    std::copy(phase + i, phase + n, x);
    sincos(x, s, c);
    std::copy(s, s + (n - i), sine + i);
    std::copy(c, c + (n - i), cosine + i);
  }
}

}  // namespace frictune::internal
