#pragma once
// The AVX half of batch_math: compiled with -mavx in its own file, called only on CPUs
// that have AVX. Same contracts as batch_atan2 and batch_sincos.
#include <cstddef>

namespace sidestep::avx {

void atan2(const double* y, const double* x, double* out, std::size_t n);
void sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n);

}  // namespace sidestep::avx
