// The exact filter for several threats against brute force over a fine heading grid:
// the nearest free heading, and where the arcs cover the circle the least-violating one
// (keep every barrier a step ahead if some heading can, with the best normalised margin
// among those; else the best least barrier a step ahead).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/rng.h"
#include "core/safety_filter.h"
#include "random_draws.h"

namespace sidestep {
namespace {

constexpr int kGrid = 20000;  // headings on the circle, 3.1e-4 rad apart
constexpr double kStep = 2.0 * kPi / kGrid;

// The filter's constants and the aircraft's speed, as the arcs were made.
struct FilterSetting {
  double alpha = 1.0;     // 1/s
  double speed = 1.0;     // m/s
  double radius = 1.0;    // m
  double horizon = 0.01;  // s
  Lookahead lookahead() const { return {.alpha = alpha, .radius = radius, .horizon = horizon}; }
};

// The distance (m) at which E6 gives an arc this wide, by bisection on E6 itself
// (the half-width falls as the distance grows): independent of barrier_ahead's root.
double distance_of(double half_width, const FilterSetting& ahead) {
  double near = 1e-9, far = 1e3;  // m
  for (int k = 0; k < 200; ++k) {
    const double d = 0.5 * (near + far);
    const double w = std::acos(half_width_cos(d, d * d - ahead.radius * ahead.radius, ahead.speed, ahead.alpha));
    (w > half_width ? near : far) = d;
  }
  return 0.5 * (near + far);
}

// The least barrier a step ahead, min_k h_k - 2 tau v d_k cos(theta - bearing_k) (m^2),
// from the threats' distances.
double least_barrier_ahead(const std::vector<UnsafeArc>& arcs, const std::vector<double>& dist,
                           const FilterSetting& ahead, double th) {
  double m = INFINITY;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const double h = dist[k] * dist[k] - ahead.radius * ahead.radius;
    m = std::min(m, h - 2.0 * ahead.horizon * ahead.speed * dist[k] * std::cos(th - arcs[k].bearing));
  }
  return m;
}

// The least normalised CBF margin, min_k cos(Delta_k) - cos(theta - bearing_k).
double least_margin(const std::vector<UnsafeArc>& arcs, double th) {
  double m = INFINITY;
  for (const UnsafeArc& a : arcs) m = std::min(m, std::cos(a.half_width) - std::cos(th - a.bearing));
  return m;
}

// Inside some arc by more than rounding (the filter returns arc ends, which are safe).
bool covered(const std::vector<UnsafeArc>& arcs, double th) {
  for (const UnsafeArc& a : arcs)
    if (std::abs(wrap(th - a.bearing)) < a.half_width - 1e-12) return true;
  return false;
}

std::vector<UnsafeArc> random_arcs(Random& r, int count, double widest) {
  std::vector<UnsafeArc> arcs(static_cast<std::size_t>(count));
  for (UnsafeArc& a : arcs) a.bearing = wrap(2.0 * kPi * r.uniform()), a.half_width = widest * r.uniform();
  return arcs;
}

// A CBF gain, speed, radius and horizon for trial `trial`: the step's own horizon and a
// long one, under which the threats' sinusoids cross more often.
FilterSetting lookahead_for(Random& r, int trial) {
  return {.alpha = 0.5 + 2.0 * r.uniform(), .speed = 0.5 + r.uniform(), .radius = 0.5 + r.uniform(),
          .horizon = trial % 2 == 0 ? 0.01 : 0.5 + r.uniform()};
}

// The filter's least-violating heading against the grid: where some grid heading keeps
// every barrier a step ahead at 0 or more, the heading keeps them too and reaches the
// best least normalised margin among those grid headings (and no better than the grid
// allows: the margin changes by at most 1 per radian); where none does, it reaches the
// grid's best least barrier a step ahead (which changes by at most max_k 2 tau v d_k per
// radian). Returns which: 0 every grid heading keeps every barrier, 1 some do, 2 none.
int expect_least_violating(const std::vector<UnsafeArc>& arcs, const FilterSetting& ahead,
                            double heading, int trial) {
  std::vector<double> dist;
  double slope = 0.0;  // m^2 per rad
  for (const UnsafeArc& a : arcs) {
    dist.push_back(distance_of(a.half_width, ahead));
    slope = std::max(slope, 2.0 * ahead.horizon * ahead.speed * dist.back());
  }
  double best_margin = -INFINITY, best_ahead = -INFINITY, worst_ahead = INFINITY;
  for (int g = 0; g < kGrid; ++g) {
    const double th = -kPi + g * kStep, a = least_barrier_ahead(arcs, dist, ahead, th);
    best_ahead = std::max(best_ahead, a), worst_ahead = std::min(worst_ahead, a);
    if (a >= 0.0) best_margin = std::max(best_margin, least_margin(arcs, th));
  }
  const double ahead_got = least_barrier_ahead(arcs, dist, ahead, heading);
  const double rounding = 1e-9 * (1.0 + std::abs(best_ahead));
  if (best_margin > -INFINITY) {
    EXPECT_GE(ahead_got, -rounding) << "trial " << trial;
    EXPECT_GE(least_margin(arcs, heading), best_margin - 1e-9) << "trial " << trial;
    EXPECT_LE(least_margin(arcs, heading), best_margin + kStep + 1e-9) << "trial " << trial;
    return worst_ahead >= 0.0 ? 0 : 1;
  }
  EXPECT_GE(ahead_got, best_ahead - rounding) << "trial " << trial;
  if (ahead_got < 0.0) {
    EXPECT_LE(ahead_got, best_ahead + slope * kStep + rounding) << "trial " << trial;
  }
  return 2;
}

TEST(MultiArcFilter, NearestSafeHeadingAgreesWithBruteForce) {
  Random r{stream_key(7, 1)};
  int feasible = 0, covering = 0, tier[3] = {0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    const int count = 2 + static_cast<int>(r.uniform() * 5);
    const std::vector<UnsafeArc> arcs = random_arcs(r, count, trial % 3 == 0 ? 2.5 : 1.2);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    const FilterSetting ahead = lookahead_for(r, trial);
    // Brute force: the nearest grid heading outside every arc.
    double best = -1.0;
    for (int g = 0; g < kGrid; ++g) {
      const double th = -kPi + g * kStep;
      if (covered(arcs, th)) continue;
      const double d = std::abs(wrap(th - nominal));
      if (best < 0.0 || d < best) best = d;
    }
    const FilterResult f = filter_many(arcs, nominal, ahead.lookahead(), ahead.speed);
    if (best >= 0.0) {
      ++feasible;
      ASSERT_TRUE(f.feasible) << "trial " << trial;
      EXPECT_FALSE(covered(arcs, f.heading)) << "trial " << trial;
      EXPECT_LE(std::abs(wrap(f.heading - nominal)), best + 1e-12) << "trial " << trial;
      EXPECT_GE(std::abs(wrap(f.heading - nominal)), best - kStep) << "trial " << trial;
      EXPECT_EQ(f.active, f.heading != nominal) << "trial " << trial;
    } else {
      ++covering;  // covered circle (or gaps narrower than the grid)
      if (!f.feasible) ++tier[expect_least_violating(arcs, ahead, f.heading, trial)];
    }
  }
  EXPECT_GT(feasible, 1000);
  EXPECT_GT(covering, 100);
  EXPECT_GT(tier[2], 100);  // mostly covered by threats inside the radius
}

TEST(MultiArcFilter, CoveringSetsTakeTheLeastViolatingHeading) {
  Random r{stream_key(8, 1)};
  int tier[3] = {0, 0, 0};
  for (int trial = 0; trial < 500; ++trial) {
    // Arcs wider than the gaps between evenly spread bearings always cover the circle.
    const int count = 2 + static_cast<int>(r.uniform() * 4);
    std::vector<UnsafeArc> arcs(static_cast<std::size_t>(count));
    const double spread = 2.0 * kPi / count, offset = 2.0 * kPi * r.uniform();
    for (int k = 0; k < count; ++k) {
      arcs[static_cast<std::size_t>(k)].bearing = wrap(offset + k * spread + 0.3 * spread * (r.uniform() - 0.5));
      arcs[static_cast<std::size_t>(k)].half_width = std::min(kPi - 1e-6, 0.7 * spread + r.uniform());
    }
    const double nominal = wrap(2.0 * kPi * r.uniform());
    const FilterSetting ahead = lookahead_for(r, trial);
    const FilterResult f = filter_many(arcs, nominal, ahead.lookahead(), ahead.speed);
    ASSERT_FALSE(f.feasible) << "trial " << trial;
    EXPECT_TRUE(f.active);
    ++tier[expect_least_violating(arcs, ahead, f.heading, trial)];
  }
  EXPECT_GT(tier[2], 100);
}

// Covered circles of threats at real distances, the nearest at the separation's edge
// and the rest within 1.3 radii: all three cases of the rule, each many times.
TEST(MultiArcFilter, CoveredCirclesOfThreatsNearTheRadius) {
  Random r{stream_key(10, 1)};
  int covered_circles = 0, tier[3] = {0, 0, 0};
  for (int trial = 0; trial < 600; ++trial) {
    const FilterSetting ahead = lookahead_for(r, trial);
    const int count = 3 + static_cast<int>(r.uniform() * 4);
    const double spread = 2.0 * kPi / count, offset = 2.0 * kPi * r.uniform();
    std::vector<UnsafeArc> arcs;
    for (int k = 0; k < count; ++k) {
      const double d = ahead.radius * (k == 0 ? 0.99 + 0.03 * r.uniform() : 1.0 + 0.3 * r.uniform());
      arcs.push_back(unsafe_arc_from(wrap(offset + k * spread + 0.3 * spread * (r.uniform() - 0.5)), d,
                                     d * d - ahead.radius * ahead.radius, ahead.speed, ahead.alpha));
    }
    const FilterResult f = filter_many(arcs, wrap(2.0 * kPi * r.uniform()), ahead.lookahead(), ahead.speed);
    if (f.feasible) continue;
    ++covered_circles;
    ++tier[expect_least_violating(arcs, ahead, f.heading, trial)];
  }
  EXPECT_GT(covered_circles, 500);
  for (int t = 0; t < 3; ++t) EXPECT_GT(tier[t], 30) << "case " << t;
}

// One threat at the separation's edge and two farther off behind it, whose arcs close
// the circle. 1.0004 m off, the near one is kept a step ahead only by headings at least
// acos(h / (2 tau v d)) = 1.5308 rad from it: the heading takes that edge, where the
// normalised margin alone (the rule before 2026-12-25) flew 1.515 rad from it and lost
// separation. At 0.985 m every heading loses it a step ahead: the heading turns straight
// away from it, and flies into the far ones' arcs, which have metres to spare.
TEST(MultiArcFilter, CoveredCircleKeepsTheNearestThreatWhereItCan) {
  const FilterSetting ahead{};  // alpha 1 /s, 1 m/s, r 1 m, the step of 0.01 s
  auto arc_at = [&](double bearing, double distance) {
    return unsafe_arc_from(bearing, distance, distance * distance - 1.0, ahead.speed, ahead.alpha);
  };
  for (const double near_bearing : {0.0, 1.0, -2.5}) {
    for (const double near : {1.0004, 0.985}) {  // m
      const std::vector<UnsafeArc> arcs = {arc_at(near_bearing, near),
                                           arc_at(wrap(near_bearing + kPi - 0.5), 2.0),
                                           arc_at(wrap(near_bearing + kPi + 0.5), 2.0)};
      const FilterResult f = filter_many(arcs, near_bearing, ahead.lookahead(), ahead.speed);
      ASSERT_FALSE(f.feasible);
      const double h = near * near - 1.0, amplitude = 2.0 * ahead.horizon * ahead.speed * near;
      const double away = std::abs(wrap(f.heading - near_bearing));
      if (near > 1.0) {
        EXPECT_NEAR(away, std::acos(h / amplitude), 1e-9) << near_bearing;
        EXPECT_GE(h - amplitude * std::cos(away), -1e-15) << near_bearing;
      } else {
        EXPECT_NEAR(away, kPi, 1e-9) << near_bearing;
      }
    }
  }
}

TEST(MultiArcFilter, OneArcIsTheClosedForm) {
  Random r{stream_key(9, 1)};
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<UnsafeArc> arcs = random_arcs(r, 1, kPi);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    EXPECT_EQ(filter_many(arcs, nominal, Lookahead{}, 1.0).heading, filter_one(arcs[0], nominal));
  }
}

}  // namespace
}  // namespace sidestep
