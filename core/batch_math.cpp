#include "batch_math.h"

#include <sleef.h>

#include <cmath>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

#include "batch_math_avx.h"
#include "cpu_lanes.h"

namespace sidestep {

namespace {

// One element: SLEEF's scalar code, bit-identical to its vector lanes (checked by
// tests/test_batch_math.cpp), so a partial vector at the end changes nothing.
void atan2_scalar(const double* y, const double* x, double* out, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) out[k] = Sleef_atan2d1_u35purec(y[k], x[k]);
}

void sincos_scalar(const double* angle, double* sin_out, double* cos_out, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    const Sleef_double_2 r = Sleef_sincosd1_u35purec(angle[k]);
    sin_out[k] = r.x, cos_out[k] = r.y;
  }
}

// One SLEEF function over an array: SLEEF's portable C code (CPUs other than x86-64), or
// the AVX lanes where the CPU has AVX, then SSE2's two lanes (below). All give the same
// bits. Each element is read before it is written, so in place works.
template <auto Scalar>
void unary_scalar(const double* in, double* out, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) out[k] = Scalar(in[k]);
}

#if defined(__x86_64__)
// A last odd element goes through one SSE2 lane: the scalar code's bits (tested), and
// a third faster than it (the step's per-aircraft tanh of E8 and E10 are single calls).
template <auto Sse2>
double one_lane(double x) {
  return _mm_cvtsd_f64(Sse2(_mm_set1_pd(x)));
}

template <auto Sse2, auto Avx>
void unary(const double* in, double* out, std::size_t n) {
  std::size_t k = n >= 4 && cpu_runs_avx() ? Avx(in, out, n) : 0;
  for (; k + 2 <= n; k += 2) _mm_storeu_pd(out + k, Sse2(_mm_loadu_pd(in + k)));
  if (k < n) out[k] = one_lane<Sse2>(in[k]);
}
#endif

#if defined(__x86_64__)
// SSE2 is part of x86-64: two lanes, then the scalar code for an odd last element.
void atan2_sse2(const double* y, const double* x, double* out, std::size_t n) {
  std::size_t k = 0;
  for (; k + 2 <= n; k += 2)
    _mm_storeu_pd(out + k, Sleef_atan2d2_u35sse2(_mm_loadu_pd(y + k), _mm_loadu_pd(x + k)));
  atan2_scalar(y + k, x + k, out + k, n - k);
}

void sincos_sse2(const double* angle, double* sin_out, double* cos_out, std::size_t n) {
  std::size_t k = 0;
  for (; k + 2 <= n; k += 2) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u35sse2(_mm_loadu_pd(angle + k));
    _mm_storeu_pd(sin_out + k, r.x), _mm_storeu_pd(cos_out + k, r.y);
  }
  sincos_scalar(angle + k, sin_out + k, cos_out + k, n - k);
}
#endif

}  // namespace

void batch_atan2(const double* y, const double* x, double* out, std::size_t n) {
#if defined(__x86_64__)
  const std::size_t k = n >= 4 && cpu_runs_avx() ? avx::atan2(y, x, out, n) : 0;
  atan2_sse2(y + k, x + k, out + k, n - k);
#else
  atan2_scalar(y, x, out, n);
#endif
}

// The function's whole-array path: AVX and SSE2 lanes on x86-64, the portable C code
// elsewhere (the same bits either way).
#if defined(__x86_64__)
#define SIDESTEP_SLEEF_UNARY(f) unary<Sleef_##f##d2_u35sse2, avx::f>
#else
#define SIDESTEP_SLEEF_UNARY(f) unary_scalar<Sleef_##f##d1_u35purec>
#endif

void batch_cos(const double* angle, double* out, std::size_t n) { SIDESTEP_SLEEF_UNARY(cos)(angle, out, n); }
void batch_acos(const double* x, double* out, std::size_t n) { SIDESTEP_SLEEF_UNARY(acos)(x, out, n); }
void batch_tanh(const double* x, double* out, std::size_t n) { SIDESTEP_SLEEF_UNARY(tanh)(x, out, n); }

// What a batch of one computes: one SSE2 lane on x86-64, else the portable C code;
// atan2 and sincos take the portable C code for an odd last element on every CPU.
#if defined(__x86_64__)
#define SIDESTEP_SLEEF_ONE(f) one_lane<Sleef_##f##d2_u35sse2>
#else
#define SIDESTEP_SLEEF_ONE(f) Sleef_##f##d1_u35purec
#endif

double batch_cos_one(double angle) { return SIDESTEP_SLEEF_ONE(cos)(angle); }
double batch_acos_one(double x) { return SIDESTEP_SLEEF_ONE(acos)(x); }
double batch_tanh_one(double x) { return SIDESTEP_SLEEF_ONE(tanh)(x); }
double batch_atan2_one(double y, double x) { return Sleef_atan2d1_u35purec(y, x); }

SinCos batch_sincos_one(double angle) {
  const Sleef_double_2 r = Sleef_sincosd1_u35purec(angle);
  return {r.x, r.y};
}

void batch_normalise(double* x, double* y, std::size_t n) {
  std::size_t k = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx()) k = avx::normalise(x, y, n);
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
  for (; k + 2 <= n; k += 2) {
    const __m128d gx = _mm_loadu_pd(x + k), gy = _mm_loadu_pd(y + k);
    const __m128d len = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(gx, gx), _mm_mul_pd(gy, gy)));
    const __m128d some = _mm_cmpgt_pd(len, zero);  // all ones where len > 0
    const __m128d divisor = _mm_or_pd(_mm_and_pd(some, len), _mm_andnot_pd(some, one));
    _mm_storeu_pd(x + k, _mm_and_pd(some, _mm_div_pd(gx, divisor)));  // else +0
    _mm_storeu_pd(y + k, _mm_and_pd(some, _mm_div_pd(gy, divisor)));
  }
#endif
  for (; k < n; ++k) {
    const double len = std::sqrt(x[k] * x[k] + y[k] * y[k]);
    x[k] = len > 0.0 ? x[k] / len : 0.0;
    y[k] = len > 0.0 ? y[k] / len : 0.0;
  }
}

double portable_exp(double x) { return Sleef_expd1_u10purec(x); }
double portable_log(double x) { return Sleef_logd1_u10purec(x); }

void batch_sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n) {
#if defined(__x86_64__)
  const std::size_t k = n >= 4 && cpu_runs_avx() ? avx::sincos(angle, sin_out, cos_out, n) : 0;
  sincos_sse2(angle + k, sin_out + k, cos_out + k, n - k);
#else
  sincos_scalar(angle, sin_out, cos_out, n);
#endif
}

}  // namespace sidestep
