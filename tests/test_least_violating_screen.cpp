// The least-violating heading's search skips the headings that a cheap bound shows cannot
// win (core/safety_filter.cpp, QuickLeast). That must not change a single choice: here the
// rule is written out plainly, every candidate evaluated with one cos per threat as
// before the screening (2026-12-25), and the filter's heading must equal it to the bit,
// on random covered circles, on mirror-image ones (whose two best headings tie) and on
// threats at the separation's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/angles.h"
#include "core/batch_math.h"
#include "core/rng.h"
#include "core/safety_filter.h"
#include "random_draws.h"

namespace sidestep {
namespace {

struct Term {
  double bearing, offset, amplitude;  // rad, -, -
};

double least(const std::vector<Term>& terms, double th) {
  double m = std::numeric_limits<double>::infinity();
  for (const Term& t : terms) m = std::min(m, t.offset - t.amplitude * batch_cos_one(th - t.bearing));
  return m;
}

// Every candidate in the filter's order (nominal, edges, per term its peak and its
// crossings with the later terms), the first strictly best kept.
template <class Allowed>
double plain_max_of_least(const std::vector<Term>& terms, double nominal, const std::vector<double>& edges,
                          const Allowed& allowed) {
  double best = nominal, best_m = allowed(nominal) ? least(terms, nominal) : -INFINITY;
  auto consider = [&](double th) {
    if (const double m = least(terms, th); m > best_m) best_m = m, best = th;
  };
  for (double th : edges) consider(th);
  for (std::size_t a = 0; a < terms.size(); ++a) {
    if (allowed(terms[a].bearing + kPi)) consider(terms[a].bearing + kPi);
    for (std::size_t b = a + 1; b < terms.size(); ++b) {
      const SinCos ua = batch_sincos_one(terms[a].bearing), ub = batch_sincos_one(terms[b].bearing);
      const double px = terms[a].amplitude * ua.cos - terms[b].amplitude * ub.cos;
      const double py = terms[a].amplitude * ua.sin - terms[b].amplitude * ub.sin;
      const double r = std::hypot(px, py), c = terms[a].offset - terms[b].offset;
      if (r <= 0.0 || std::abs(c) > r) continue;
      const double psi = batch_atan2_one(py, px), off = batch_acos_one(c / r);
      if (allowed(psi + off)) consider(psi + off);
      if (allowed(psi - off)) consider(psi - off);
    }
  }
  return wrap(best);
}

// The two tiers of docs/model.md ("Many aircraft", the filter), unscreened.
double plain_least_violating(const std::vector<UnsafeArc>& arcs, double nominal, const Lookahead& ahead,
                             double v) {
  std::vector<Term> barriers, margins;
  std::vector<UnsafeArc> losing;
  bool lost_anyway = false;
  for (const UnsafeArc& arc : arcs) {
    const double c = batch_cos_one(arc.half_width), a = ahead.alpha, r = ahead.radius;
    const double d = (2.0 * v * c + std::sqrt(4.0 * v * v * c * c + a * a * r * r)) / a;
    const Term b{arc.bearing, d * d - r * r, 2.0 * ahead.horizon * v * d};
    barriers.push_back(b), margins.push_back({arc.bearing, c, 1.0});
    if (b.offset >= b.amplitude) continue;
    if (b.offset <= -b.amplitude) lost_anyway = true;
    else losing.push_back({b.bearing, batch_acos_one(b.offset / b.amplitude)});
  }
  auto any = [](double) { return true; };
  if (!lost_anyway && losing.empty()) return plain_max_of_least(margins, nominal, {}, any);
  const std::vector<HeadingInterval> keep = lost_anyway ? std::vector<HeadingInterval>{} : free_headings(losing);
  if (keep.empty()) return plain_max_of_least(barriers, nominal, {}, any);
  std::vector<double> edges;
  for (const HeadingInterval& h : keep) edges.push_back(h.from), edges.push_back(h.to);
  return plain_max_of_least(margins, nominal, edges, [&](double th) { return least(barriers, th) >= 0.0; });
}

// Threats at distances from just inside the radius to `farthest` radii, spread round the
// circle so that their arcs often cover it.
std::vector<UnsafeArc> threats(Random& r, int count, double farthest, const Lookahead& ahead, double v) {
  std::vector<UnsafeArc> arcs;
  const double offset = 2.0 * kPi * r.uniform(), spread = 2.0 * kPi / count;
  for (int k = 0; k < count; ++k) {
    const double d = ahead.radius * (0.985 + (farthest - 0.985) * r.uniform());
    arcs.push_back(unsafe_arc_from(wrap(offset + k * spread + 0.4 * spread * (r.uniform() - 0.5)), d,
                                   d * d - ahead.radius * ahead.radius, v, ahead.alpha));
  }
  return arcs;
}

void expect_same_heading(const std::vector<UnsafeArc>& arcs, double nominal, const Lookahead& ahead, double v,
                         int& covered, int trial) {
  const FilterResult f = filter_many(arcs, nominal, ahead, v);
  if (f.feasible) return;
  ++covered;
  // EXPECT_EQ on doubles is exact equality, the point of this test.
  EXPECT_EQ(f.heading, plain_least_violating(arcs, nominal, ahead, v)) << "trial " << trial;
}

TEST(LeastViolatingScreen, SameHeadingAsEveryCandidateEvaluated) {
  Random r{stream_key(11, 1)};
  int covered = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Lookahead ahead{.alpha = 0.5 + 2.0 * r.uniform(), .radius = 0.5 + r.uniform(),
                          .horizon = trial % 3 == 0 ? 0.5 * r.uniform() : 0.01};
    const double v = 0.5 + r.uniform();
    const int count = 2 + static_cast<int>(r.uniform() * 9);
    const std::vector<UnsafeArc> arcs = threats(r, count, trial % 2 == 0 ? 1.4 : 3.0, ahead, v);
    expect_same_heading(arcs, wrap(2.0 * kPi * r.uniform()), ahead, v, covered, trial);
  }
  EXPECT_GT(covered, 2000);
}

// Threats mirrored about the nominal heading: the best headings come in mirror pairs of
// (nearly) equal value, so the first-found-wins rule decides, and the screen must not
// skip the one it keeps.
TEST(LeastViolatingScreen, MirrorImageThreatsTieTheSameWay) {
  Random r{stream_key(12, 1)};
  int covered = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Lookahead ahead{};
    const double v = 1.0, axis = wrap(2.0 * kPi * r.uniform());
    std::vector<UnsafeArc> arcs;
    const int pairs = 1 + static_cast<int>(r.uniform() * 4);
    for (int k = 0; k < pairs; ++k) {
      const double off = kPi * r.uniform(), d = 0.99 + 0.6 * r.uniform();
      for (double side : {+1.0, -1.0})
        arcs.push_back(unsafe_arc_from(wrap(axis + side * off), d, d * d - 1.0, v, ahead.alpha));
    }
    if (trial % 2 == 0) {  // one more on the axis, ahead or behind
      const double d = 0.99 + 0.3 * r.uniform();
      arcs.push_back(unsafe_arc_from(trial % 4 == 0 ? axis : wrap(axis + kPi), d, d * d - 1.0, v, ahead.alpha));
    }
    expect_same_heading(arcs, axis, ahead, v, covered, trial);
  }
  EXPECT_GT(covered, 300);
}

}  // namespace
}  // namespace sidestep
