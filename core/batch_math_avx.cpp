// Compiled with -mavx. Uses intrinsics, plain loops and core/avx_lanes.h only: an inline
// function from a header shared with other files, compiled here, could be picked by the
// linker for non-AVX callers.
#include "batch_math_avx.h"

#include <sleef.h>

#include "avx_lanes.h"

namespace sidestep::avx {

std::size_t atan2(const double* y, const double* x, double* out, std::size_t n) {
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4)
    _mm256_storeu_pd(out + k, Sleef_atan2d4_u35avx(_mm256_loadu_pd(y + k), _mm256_loadu_pd(x + k)));
  return k;
}

std::size_t sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n) {
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u35avx(_mm256_loadu_pd(angle + k));
    _mm256_storeu_pd(sin_out + k, r.x), _mm256_storeu_pd(cos_out + k, r.y);
  }
  return k;
}

namespace {

// Whole vectors of one SLEEF function; each is loaded before it is stored (in place works).
template <auto F>
std::size_t unary(const double* in, double* out, std::size_t n) {
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) _mm256_storeu_pd(out + k, F(_mm256_loadu_pd(in + k)));
  return k;
}

}  // namespace

std::size_t cos(const double* angle, double* out, std::size_t n) {
  return unary<Sleef_cosd4_u35avx>(angle, out, n);
}

std::size_t acos(const double* x, double* out, std::size_t n) {
  return unary<Sleef_acosd4_u35avx>(x, out, n);
}

std::size_t tanh(const double* x, double* out, std::size_t n) {
  return unary<Sleef_tanhd4_u35avx>(x, out, n);
}

std::size_t normalise(double* x, double* y, std::size_t n) {
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {  // batch_math.cpp's two lanes, four at a time
    const __m256d gx = _mm256_loadu_pd(x + k), gy = _mm256_loadu_pd(y + k);
    const __m256d len = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(gx, gx), _mm256_mul_pd(gy, gy)));
    const __m256d some = _mm256_cmp_pd(len, zero, _CMP_GT_OQ);  // all ones where len > 0
    const __m256d divisor = lanes::select(some, len, one);
    _mm256_storeu_pd(x + k, _mm256_and_pd(some, _mm256_div_pd(gx, divisor)));  // else +0
    _mm256_storeu_pd(y + k, _mm256_and_pd(some, _mm256_div_pd(gy, divisor)));
  }
  return k;
}

}  // namespace sidestep::avx
