// The exact filter for several threats against brute force over a fine heading grid.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/rng.h"
#include "core/safety_filter.h"

namespace sidestep {
namespace {

constexpr int kGrid = 20000;  // headings on the circle, 3.1e-4 rad apart
constexpr double kStep = 2.0 * kPi / kGrid;

double margin(const std::vector<UnsafeArc>& arcs, double th) {
  double m = 2.0;
  for (const UnsafeArc& a : arcs) m = std::min(m, std::cos(a.half_width) - std::cos(th - a.bearing));
  return m;
}

// Inside some arc by more than rounding (the filter returns arc ends, which are safe).
bool covered(const std::vector<UnsafeArc>& arcs, double th) {
  for (const UnsafeArc& a : arcs)
    if (std::abs(wrap(th - a.bearing)) < a.half_width - 1e-12) return true;
  return false;
}

struct Random {
  std::uint64_t key, n = 0;
  double uniform() { return unit_uniform(splitmix64(key ^ n++)); }
};

std::vector<UnsafeArc> random_arcs(Random& r, int count, double widest) {
  std::vector<UnsafeArc> arcs(static_cast<std::size_t>(count));
  for (UnsafeArc& a : arcs) a.bearing = wrap(2.0 * kPi * r.uniform()), a.half_width = widest * r.uniform();
  return arcs;
}

TEST(MultiArcFilter, NearestSafeHeadingAgreesWithBruteForce) {
  Random r{stream_key(7, 1)};
  int feasible = 0, covering = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int count = 2 + static_cast<int>(r.uniform() * 5);
    const std::vector<UnsafeArc> arcs = random_arcs(r, count, trial % 3 == 0 ? 2.5 : 1.2);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    // Brute force: the nearest grid heading outside every arc.
    double best = -1.0;
    for (int g = 0; g < kGrid; ++g) {
      const double th = -kPi + g * kStep;
      if (covered(arcs, th)) continue;
      const double d = std::abs(wrap(th - nominal));
      if (best < 0.0 || d < best) best = d;
    }
    const FilterResult f = filter_many(arcs, nominal);
    if (best >= 0.0) {
      ++feasible;
      ASSERT_TRUE(f.feasible) << "trial " << trial;
      EXPECT_FALSE(covered(arcs, f.heading)) << "trial " << trial;
      EXPECT_LE(std::abs(wrap(f.heading - nominal)), best + 1e-12) << "trial " << trial;
      EXPECT_GE(std::abs(wrap(f.heading - nominal)), best - kStep) << "trial " << trial;
      EXPECT_EQ(f.active, f.heading != nominal) << "trial " << trial;
    } else {
      // Covered circle (or gaps narrower than the grid): the least-violating heading.
      ++covering;
      double best_margin = -3.0;
      for (int g = 0; g < kGrid; ++g) best_margin = std::max(best_margin, margin(arcs, -kPi + g * kStep));
      if (!f.feasible) {
        EXPECT_GE(margin(arcs, f.heading), best_margin - 1e-9) << "trial " << trial;
        EXPECT_LT(margin(arcs, f.heading), best_margin + kStep) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(feasible, 1000);
  EXPECT_GT(covering, 100);
}

TEST(MultiArcFilter, CoveringSetsTakeTheLeastViolatingHeading) {
  Random r{stream_key(8, 1)};
  for (int trial = 0; trial < 500; ++trial) {
    // Arcs wider than the gaps between evenly spread bearings always cover the circle.
    const int count = 2 + static_cast<int>(r.uniform() * 4);
    std::vector<UnsafeArc> arcs(static_cast<std::size_t>(count));
    const double spread = 2.0 * kPi / count, offset = 2.0 * kPi * r.uniform();
    for (int k = 0; k < count; ++k) {
      arcs[static_cast<std::size_t>(k)].bearing = wrap(offset + k * spread + 0.3 * spread * (r.uniform() - 0.5));
      arcs[static_cast<std::size_t>(k)].half_width = std::min(kPi, 0.7 * spread + r.uniform());
    }
    const double nominal = wrap(2.0 * kPi * r.uniform());
    double best_margin = -3.0;
    for (int g = 0; g < kGrid; ++g) best_margin = std::max(best_margin, margin(arcs, -kPi + g * kStep));
    const FilterResult f = filter_many(arcs, nominal);
    ASSERT_FALSE(f.feasible) << "trial " << trial;
    EXPECT_TRUE(f.active);
    EXPECT_GE(margin(arcs, f.heading), best_margin - 1e-9) << "trial " << trial;
  }
}

TEST(MultiArcFilter, OneArcIsTheClosedForm) {
  Random r{stream_key(9, 1)};
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<UnsafeArc> arcs = random_arcs(r, 1, kPi);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    EXPECT_EQ(filter_many(arcs, nominal).heading, filter_one(arcs[0], nominal));
  }
}

}  // namespace
}  // namespace sidestep
