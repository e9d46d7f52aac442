#pragma once
// Angle helpers shared by the whole model. All angles are radians.
#include <cmath>

namespace sidestep {

inline constexpr double kPi = 3.14159265358979323846;

// wrap(a) = (a + pi) mod 2pi - pi, in [-pi, pi) (the paper's angle operator).
inline double wrap(double a) {
  double m = std::fmod(a + kPi, 2.0 * kPi);
  if (m < 0.0) m += 2.0 * kPi;
  return m - kPi;
}

}  // namespace sidestep
