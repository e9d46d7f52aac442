#include "claims.h"

#include <algorithm>
#include <cmath>

#include "core/sweep.h"

namespace sidestep::app::repro {

double binomial_two_sided_p(int k, int n) {
  if (n <= 0) return 1.0;
  const double distance = std::abs(k - n / 2.0);
  double p = 0.0;
  for (int i = 0; i <= n; ++i)  // P(X = i) = C(n, i) / 2^n, through logarithms
    if (std::abs(i - n / 2.0) >= distance - 1e-9)
      p += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                    n * std::log(2.0));
  return std::min(1.0, p);
}

bool splits_unevenly(int anticlockwise, int runs) {
  return binomial_two_sided_p(anticlockwise, runs) < kSplitTestLevel;
}

bool counts_as_blocked(double longest_blocking_s) { return longest_blocking_s >= kBlockedAfter; }

bool similar_saving(double a, double b) { return std::abs(a - b) * 100.0 <= kSimilarSavingPoints; }

bool opinions_unequal(double integral_a, double integral_b) {
  const double lo = std::min(integral_a, integral_b), hi = std::max(integral_a, integral_b);
  return lo < kUnequalOpinionRatio * hi;
}

bool agrees_with_closed_form(double numerical, double closed_form) {
  return std::abs(numerical - closed_form) <= kClosedFormTolerance * std::max(1.0, std::abs(closed_form));
}

bool far_above(double attention, double critical_attention) {
  return attention >= kFarAboveFactor * critical_attention;
}

}  // namespace sidestep::app::repro
