#pragma once
// Elementwise atan2 and sincos over arrays, by SLEEF's vector functions (error at most
// 3.5 ulp, about 8e-16 rad on a heading). Their AVX, SSE2 and scalar versions return
// the same bits, so results depend neither on the CPU nor on how a loop is split into
// chunks, and four lanes cost about what one libm call does.
#include <cstddef>

namespace sidestep {

// out[k] = atan2(y[k], x[k]) for k < n, in rad. out may alias neither input.
void batch_atan2(const double* y, const double* x, double* out, std::size_t n);

// sin_out[k] = sin(angle[k]), cos_out[k] = cos(angle[k]) for k < n.
void batch_sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n);

// One element with the same bits as the batches (for one-off and reference uses).
inline double batch_atan2_one(double y, double x) {
  double out = 0.0;
  batch_atan2(&y, &x, &out, 1);
  return out;
}

struct SinCos {
  double sin = 0.0, cos = 0.0;
};

inline SinCos batch_sincos_one(double angle) {
  SinCos out;
  batch_sincos(&angle, &out.sin, &out.cos, 1);
  return out;
}

}  // namespace sidestep
