// Steps in which no pair is within the sensing radius: the pair arrays are empty, and
// the step must neither touch them (under UBSan, &v[0] of an empty vector was a
// reference bound to a null pointer; scenarios/eight.toml has such steps) nor let
// them change the aircraft: each flies straight at its target, unfiltered.
#include <gtest/gtest.h>

#include <cmath>

#include "core/run.h"
#include "core/simulation.h"

namespace sidestep {
namespace {

// count (2 to 4) aircraft 100 m apart, each flying 50 m north, without noise.
Scenario far_apart(std::size_t count) {
  Scenario s = default_scenario();
  s.name = "far apart";
  s.model.noise_std = 0.0;
  s.model.sensing_radius = 5.0;  // m; the aircraft are 100 m apart
  for (const char* name : {"A1", "A2", "A3", "A4"}) {
    if (s.aircraft.size() == count) break;
    const double k = static_cast<double>(s.aircraft.size());
    AircraftDef a;
    a.name = name;
    a.start = {100.0 * k, 0.0};
    a.target = {100.0 * k, 50.0};
    s.aircraft.push_back(a);
  }
  return s;
}

TEST(StepWithoutPairs, AircraftFlyStraightAndTheClosestPairIsInfinite) {
  for (int threads : {1, 2}) {
    const Scenario s = far_apart(1 + static_cast<std::size_t>(threads) * 2);
    State st = initial_state(s);
    StepWork work(threads);
    for (int k = 0; k < 10; ++k) {
      step(s, st, work);
      ASSERT_TRUE(st.pairs.empty());
      EXPECT_EQ(work.output.min_distance, kInf);
      EXPECT_EQ(work.output.infeasible_count, 0);
      for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
        EXPECT_EQ(work.output.commands.safe[i], work.output.commands.desired[i]);
        EXPECT_EQ(work.output.commands.mode[i], Mode::cruising);
        EXPECT_EQ(work.output.commands.attention[i], 0.0);
      }
    }
    for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
      EXPECT_NEAR(st.x[i], s.aircraft[i].start[0], 1e-12);
      EXPECT_NEAR(st.y[i], 10 * s.sim.dt * s.model.speed, 1e-12);  // 10 steps north
    }
  }
}

TEST(StepWithoutPairs, AWholeRunKeepsFullSeparation) {
  const Summary r = run(far_apart(2)).summary;
  EXPECT_EQ(r.min_separation, kInf);
  EXPECT_EQ(r.safety_violations, 0);
  for (const AircraftSummary& a : r.aircraft) EXPECT_TRUE(a.arrived) << a.name;
}

}  // namespace
}  // namespace sidestep
