// The exact filter for several threats against brute force over a fine heading grid:
// the nearest free heading, and where the arcs cover the circle the least-violating one.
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

// The distance (m) at which E6 gives an arc this wide, by bisection on E6 itself
// (the half-width falls as the distance grows): independent of barrier_ahead's root.
double distance_of(double half_width, const Lookahead& ahead) {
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
                           const Lookahead& ahead, double th) {
  double m = INFINITY;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const double h = dist[k] * dist[k] - ahead.radius * ahead.radius;
    m = std::min(m, h - 2.0 * ahead.horizon * ahead.speed * dist[k] * std::cos(th - arcs[k].bearing));
  }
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

// A CBF gain, speed, radius and horizon for trial `trial`: the step's own horizon and a
// long one, under which the threats' sinusoids cross more often.
Lookahead lookahead_for(Random& r, int trial) {
  return {.alpha = 0.5 + 2.0 * r.uniform(), .speed = 0.5 + r.uniform(), .radius = 0.5 + r.uniform(),
          .horizon = trial % 2 == 0 ? 0.01 : 0.5 + r.uniform()};
}

// The filter's least-violating heading reaches the grid's best least barrier a step
// ahead, and is no better than the grid allows (the barrier changes by at most
// max_k 2 tau v d_k per radian).
void expect_least_violating(const std::vector<UnsafeArc>& arcs, const Lookahead& ahead,
                            double heading, int trial) {
  std::vector<double> dist;
  double slope = 0.0;  // m^2 per rad
  for (const UnsafeArc& a : arcs) {
    dist.push_back(distance_of(a.half_width, ahead));
    slope = std::max(slope, 2.0 * ahead.horizon * ahead.speed * dist.back());
  }
  double best = -INFINITY;
  for (int g = 0; g < kGrid; ++g)
    best = std::max(best, least_barrier_ahead(arcs, dist, ahead, -kPi + g * kStep));
  const double got = least_barrier_ahead(arcs, dist, ahead, heading);
  const double rounding = 1e-9 * (1.0 + std::abs(best));
  EXPECT_GE(got, best - rounding) << "trial " << trial;
  EXPECT_LE(got, best + slope * kStep + rounding) << "trial " << trial;
}

TEST(MultiArcFilter, NearestSafeHeadingAgreesWithBruteForce) {
  Random r{stream_key(7, 1)};
  int feasible = 0, covering = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int count = 2 + static_cast<int>(r.uniform() * 5);
    const std::vector<UnsafeArc> arcs = random_arcs(r, count, trial % 3 == 0 ? 2.5 : 1.2);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    const Lookahead ahead = lookahead_for(r, trial);
    // Brute force: the nearest grid heading outside every arc.
    double best = -1.0;
    for (int g = 0; g < kGrid; ++g) {
      const double th = -kPi + g * kStep;
      if (covered(arcs, th)) continue;
      const double d = std::abs(wrap(th - nominal));
      if (best < 0.0 || d < best) best = d;
    }
    const FilterResult f = filter_many(arcs, nominal, ahead);
    if (best >= 0.0) {
      ++feasible;
      ASSERT_TRUE(f.feasible) << "trial " << trial;
      EXPECT_FALSE(covered(arcs, f.heading)) << "trial " << trial;
      EXPECT_LE(std::abs(wrap(f.heading - nominal)), best + 1e-12) << "trial " << trial;
      EXPECT_GE(std::abs(wrap(f.heading - nominal)), best - kStep) << "trial " << trial;
      EXPECT_EQ(f.active, f.heading != nominal) << "trial " << trial;
    } else {
      ++covering;  // covered circle (or gaps narrower than the grid)
      if (!f.feasible) expect_least_violating(arcs, ahead, f.heading, trial);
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
      arcs[static_cast<std::size_t>(k)].half_width = std::min(kPi - 1e-6, 0.7 * spread + r.uniform());
    }
    const double nominal = wrap(2.0 * kPi * r.uniform());
    const Lookahead ahead = lookahead_for(r, trial);
    const FilterResult f = filter_many(arcs, nominal, ahead);
    ASSERT_FALSE(f.feasible) << "trial " << trial;
    EXPECT_TRUE(f.active);
    expect_least_violating(arcs, ahead, f.heading, trial);
  }
}

// One threat at the separation's edge and two farther off behind it, whose arcs close
// the circle: the heading turns straight away from the near one, whose barrier is the
// one about to be lost, and flies into the far ones' arcs, which have metres to spare.
// (Judged by the angles alone, as the filter did before 2026-12-25, it flew 1.63 rad
// from straight away, nearly abeam of the near threat.)
TEST(MultiArcFilter, CoveredCircleTurnsAwayFromTheNearestThreat) {
  const Lookahead ahead{};  // alpha 1 /s, 1 m/s, r 1 m, the step of 0.01 s
  auto arc_at = [&](double bearing, double distance) {
    return unsafe_arc_from(bearing, distance, distance * distance - 1.0, ahead.speed, ahead.alpha);
  };
  for (const double near_bearing : {0.0, 1.0, -2.5}) {
    const std::vector<UnsafeArc> arcs = {arc_at(near_bearing, 1.005),
                                         arc_at(wrap(near_bearing + kPi - 0.5), 2.0),
                                         arc_at(wrap(near_bearing + kPi + 0.5), 2.0)};
    const FilterResult f = filter_many(arcs, near_bearing, ahead);
    ASSERT_FALSE(f.feasible);
    EXPECT_LT(std::abs(wrap(f.heading - (near_bearing + kPi))), 1e-6) << near_bearing;
  }
}

TEST(MultiArcFilter, OneArcIsTheClosedForm) {
  Random r{stream_key(9, 1)};
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<UnsafeArc> arcs = random_arcs(r, 1, kPi);
    const double nominal = wrap(2.0 * kPi * r.uniform());
    EXPECT_EQ(filter_many(arcs, nominal, Lookahead{}).heading, filter_one(arcs[0], nominal));
  }
}

}  // namespace
}  // namespace sidestep
