// The paper's symmetric crossing over many seeds: the filter alone blocks; with
// opinions nobody blocks, both swap directions occur and separation is kept.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/run.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

constexpr int kSeeds = 100;
constexpr double kBlockedSeconds = 1.0;  // a run is blocked at >= 1 s in blocking mode
// With opinions an aircraft is briefly classified as blocking while the opinions
// form (0.33 s on average, 1.01 s at most over 200 seeds, docs/model.md).
constexpr double kLongestTransient = 1.5;  // s

double max_blocking(const Summary& s) {
  double m = 0.0;
  for (const AircraftSummary& a : s.aircraft) m = std::max(m, a.time_blocking);
  return m;
}

TEST(SymmetricCrossing, FilterAloneBlocksInEverySeed) {
  const Scenario base = testing::shipped("symmetric.toml", {"opinion.enabled=false"});
  double total_blocking = 0.0;
  int deadlocked = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Scenario s = base;
    s.sim.seed = seed;
    const Summary r = run(s).summary;
    for (const AircraftSummary& a : r.aircraft) {
      EXPECT_GE(a.time_blocking, 5.0) << "seed " << seed;
      total_blocking += a.time_blocking;
    }
    deadlocked += !r.aircraft[0].arrived;
    EXPECT_GE(r.min_separation, s.model.radius - s.model.separation_tolerance);
  }
  // The reference model: about 12 s per aircraft when they recover; some never do.
  EXPECT_GT(total_blocking / (2 * kSeeds), 10.0);
  EXPECT_GT(deadlocked, 0);
}

// Total turn of the bearing from A1 to A2 over the run (rad): about +pi for an
// anticlockwise swap, -pi for a clockwise one, near 0 while they stay side by side.
struct BearingTurn {
  double total = 0.0, last = 0.0;
  bool started = false;
  void add(const State& st) {
    const double b = std::atan2(st.y[1] - st.y[0], st.x[1] - st.x[0]);
    if (started) total += wrap(b - last);
    last = b, started = true;
  }
};

TEST(SymmetricCrossing, OpinionsResolveItBothWays) {
  const Scenario base = testing::shipped("symmetric.toml");
  int clockwise = 0, anticlockwise = 0, blocked = 0;
  double blocking = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Scenario s = base;
    s.sim.seed = seed;
    BearingTurn turn;
    const RunResult r = run(s, [&](const State& before, const StepOutput&) { turn.add(before); });
    EXPECT_LT(max_blocking(r.summary), kLongestTransient) << "seed " << seed;
    blocked += max_blocking(r.summary) >= kBlockedSeconds;
    blocking += max_blocking(r.summary);
    EXPECT_EQ(r.summary.safety_violations, 0) << "seed " << seed;
    EXPECT_GE(r.summary.min_separation, 2.0 * s.model.radius) << "seed " << seed;
    for (const AircraftSummary& a : r.summary.aircraft) {
      ASSERT_TRUE(a.arrived) << "seed " << seed;
      EXPECT_LT(*a.flight_time, 34.0) << "seed " << seed;  // the filter alone: 34.4 s
    }
    EXPECT_NEAR(std::abs(turn.total), kPi, 0.5) << "seed " << seed;
    (turn.total > 0 ? anticlockwise : clockwise) += 1;
  }
  EXPECT_LE(blocked, kSeeds / 50);  // filter alone: every seed
  EXPECT_LT(blocking / kSeeds, 0.5);
  // The noise picks the direction: both occur, neither is rare.
  EXPECT_GE(clockwise, kSeeds / 5);
  EXPECT_GE(anticlockwise, kSeeds / 5);
}

}  // namespace
}  // namespace sidestep
