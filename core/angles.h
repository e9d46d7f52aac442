#pragma once
// Angle helpers shared by the whole model. All angles are radians.
#include <cmath>

namespace sidestep {

inline constexpr double kPi = 3.14159265358979323846;

// wrap(a) = (a + pi) mod 2pi - pi, in [-pi, pi) (the paper's angle operator).
// The fast paths give the same bits as fmod: fmod is exact, and so is m - 2pi for m in
// [2pi, 4pi) (Sterbenz).
inline double wrap(double a) {
  constexpr double kTwoPi = 2.0 * kPi;
  const double shifted = a + kPi;
  if (shifted >= 0.0 && shifted < kTwoPi) return shifted - kPi;
  if (shifted >= kTwoPi && shifted < 2.0 * kTwoPi) return (shifted - kTwoPi) - kPi;
  double m = std::fmod(shifted, kTwoPi);
  if (m < 0.0) m += 2.0 * kPi;
  return m - kPi;
}

}  // namespace sidestep
