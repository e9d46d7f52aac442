#pragma once
// The AVX half of batch_math: compiled with -mavx in its own file, called only on CPUs
// that have AVX. The first 4 floor(n / 4) elements of batch_atan2, batch_sincos,
// batch_cos, batch_acos, batch_tanh and batch_normalise; returns how many were done.
#include <cstddef>

namespace sidestep::avx {

std::size_t atan2(const double* y, const double* x, double* out, std::size_t n);
std::size_t sincos(const double* angle, double* sin_out, double* cos_out, std::size_t n);
std::size_t cos(const double* angle, double* out, std::size_t n);
std::size_t acos(const double* x, double* out, std::size_t n);
std::size_t tanh(const double* x, double* out, std::size_t n);
std::size_t normalise(double* x, double* y, std::size_t n);

}  // namespace sidestep::avx
