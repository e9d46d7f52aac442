#pragma once
// Elementwise atan2, sincos, cos, acos and tanh over arrays, by SLEEF's vector functions
// (error at most 3.5 ulp, about 8e-16 rad on a heading). Their AVX, SSE2 and scalar
// versions return the same bits (none uses FMA), so results depend neither on the CPU
// nor on how a loop is split into chunks, and four lanes cost about what one libm call
// does. glibc's libm instead picks an FMA variant on CPUs that have FMA, so every
// function whose result reaches a run's state comes from here (docs/scaling.md,
// "The same bits on every CPU"); sqrt is exact in IEEE arithmetic and stays std::sqrt.
#include <cstddef>

namespace sidestep {

// out[k] = atan2(y[k], x[k]) for k < n, in rad. out may alias neither input.
void batch_atan2(const double* y, const double* x, double* out, std::size_t n);

// sin_out[k] = sin(angle[k]), cos_out[k] = cos(angle[k]) for k < n.
void batch_sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n);

// out[k] = cos(angle[k]), acos(x[k]) (x in [-1, 1]), tanh(x[k]) for k < n. out may be
// the input itself (in place) but may not overlap it otherwise.
void batch_cos(const double* angle, double* out, std::size_t n);
void batch_acos(const double* x, double* out, std::size_t n);
void batch_tanh(const double* x, double* out, std::size_t n);

// (x[k], y[k]) becomes its unit vector, (0, 0) where its length is 0 (or NaN), for
// k < n: the bits of x / sqrt(x^2 + y^2) computed one at a time (sqrt and division are
// exact), four at a time with AVX, else two at a time on x86-64.
void batch_normalise(double* x, double* y, std::size_t n);

// One element with the same bits as the batches (for one-off and reference uses, and
// the step's per-aircraft tanh of E8 and E10): the code a batch runs on its last
// element, called directly.
double batch_atan2_one(double y, double x);
double batch_cos_one(double angle);
double batch_acos_one(double x);
double batch_tanh_one(double x);

// exp and log of one value by SLEEF's scalar code (1 ulp): the same bits on every CPU,
// where glibc's exp and log pick an FMA variant on CPUs that have FMA.
double portable_exp(double x);
double portable_log(double x);

struct SinCos {
  double sin = 0.0, cos = 0.0;
};

SinCos batch_sincos_one(double angle);

}  // namespace sidestep
