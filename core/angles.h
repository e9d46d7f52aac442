#pragma once
// Angle helpers shared by the whole model. All angles are radians.
#include <cmath>

namespace sidestep {

inline constexpr double kPi = 3.14159265358979323846;

// wrap(a) = (a + pi) mod 2pi - pi, in [-pi, pi) (the paper's angle operator).
// Within a turn either way of [0, 2pi) the fast path gives the same bits as fmod: fmod
// is exact, and so is m - 2pi for m in [2pi, 4pi) (Sterbenz); for m in (-2pi, 0) fmod
// returns m itself and the slow path adds the same 2pi. A difference of two headings
// falls outside [-pi, pi) a quarter of the time, so the turn is a select, not a branch.
inline double wrap(double a) {
  constexpr double kTwoPi = 2.0 * kPi;
  const double shifted = a + kPi;
  if (shifted > -kTwoPi && shifted < 2.0 * kTwoPi) {
    const double turn = shifted < 0.0 ? kTwoPi : shifted >= kTwoPi ? -kTwoPi : 0.0;
    return (shifted + turn) - kPi;  // shifted + 0.0 is shifted: it is never -0.0
  }
  double m = std::fmod(shifted, kTwoPi);
  if (m < 0.0) m += 2.0 * kPi;
  return m - kPi;
}

}  // namespace sidestep
