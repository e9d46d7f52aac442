#include "opinion_transient.h"

#include <cmath>

namespace sidestep::app::repro {

namespace {

double z_at(const Trace& t, std::size_t i, std::size_t k) {
  return std::isfinite(t.z[i][k]) ? t.z[i][k] : 0.0;  // an arrived aircraft holds no opinion
}

}  // namespace

OpinionTransient opinion_transient(const Trace& t) {
  OpinionTransient out;
  const std::size_t n = t.t.size();
  std::size_t start = n;  // the first sample with a nonzero opinion
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = 0; k < n; ++k)
      if (t.mode[i][k] == Mode::blocking) {
        out.blocking_from[i] = t.t[k], out.attention[i] = t.u[i][k];
        break;
      }
    for (std::size_t k = 0; k < n; ++k)
      if (z_at(t, i, k) != 0.0) {
        out.first_opinion[i] = z_at(t, i, k);
        start = std::min(start, k);
        break;
      }
  }
  if (start == n) return out;
  out.formed = true;
  out.opinion_from = t.t[start];
  // Settled: the first sample from which the signs agree for kSettledAfter (or to the end).
  std::size_t settled = start;
  for (std::size_t k = start; k < n; ++k) {
    if (z_at(t, 0, k) * z_at(t, 1, k) < 0.0) {
      settled = k + 1;
      continue;
    }
    if (t.t[k] - t.t[settled] >= kSettledAfter) break;  // settled <= k here
  }
  if (settled >= n) settled = n - 1;
  out.disagreement = t.t[settled] - t.t[start];
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t k = start + 1; k <= settled; ++k)
      out.sign_changes += z_at(t, i, k) * z_at(t, i, k - 1) < 0.0;
  return out;
}

double opinion_integral(const Trace& t, std::size_t i) {
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < t.t.size(); ++k)
    if (std::isfinite(t.z[i][k]) && std::isfinite(t.z[i][k + 1]))
      sum += 0.5 * (std::abs(t.z[i][k]) + std::abs(t.z[i][k + 1])) * (t.t[k + 1] - t.t[k]);
  return sum;
}

}  // namespace sidestep::app::repro
