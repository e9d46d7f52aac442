#pragma once
// tanh through exp: for |x| >= 0.55, tanh|x| = 1 - 2 / (exp(2|x|) + 1). glibc's exp is
// table-driven and about 1.6x faster than its tanh (which goes through expm1); below
// 0.55 the subtraction would cancel, so std::tanh stays. Within 2.1 ulp of the exact
// value, like std::tanh itself (tests/test_tanh_by_exp.cpp). Keeps the sign of zero,
// gives +-1 for infinities and NaN for NaN.
#include <cmath>

namespace sidestep {

inline double tanh_by_exp(double x) {
  const double a = std::abs(x);
  if (!(a >= 0.55)) return std::tanh(x);  // also NaN
  return std::copysign(1.0 - 2.0 / (std::exp(a + a) + 1.0), x);
}

}  // namespace sidestep
