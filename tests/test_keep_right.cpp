// The keep-right rule of crowds (opinion.crowd_detour, docs/model.md "Many aircraft"):
// the goal E10 steers from turns clockwise only while an aircraft has two or more
// unsafe arcs, so encounters one at a time are the paper's model, and a ring that
// converges on its centre circulates counter-clockwise around it and gets through sooner.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/crowd_table.h"
#include "core/opinion.h"
#include "core/run.h"
#include "core/simulation.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

TEST(KeepRight, TheGoalTurnsClockwiseOnlyInACrowd) {
  const double desired = 0.3, detour = 0.5;
  EXPECT_EQ(crowd_goal(desired, 0, detour), desired);
  EXPECT_EQ(crowd_goal(desired, 1, detour), desired);  // one threat: the paper's E10
  EXPECT_NEAR(crowd_goal(desired, 2, detour), desired - detour, 1e-12);
  EXPECT_NEAR(crowd_goal(desired, 7, detour), desired - detour, 1e-12);
  EXPECT_EQ(crowd_goal(desired, 7, 0.0), desired);  // off
  // Across -pi the result wraps into [-pi, pi).
  EXPECT_NEAR(crowd_goal(-3.0, 2, detour), -3.0 - detour + 2.0 * kPi, 1e-12);
}

// ring-32 with and without the rule: both arrive and keep separation; with it the last
// aircraft lands sooner (1.30x against 1.53x the straight line, docs/crowds.md).
TEST(KeepRight, RingGetsThroughSoonerAndKeepsSeparation) {
  Scenario with = testing::shipped("crowds/ring-32.toml");
  ASSERT_GT(with.opinion.crowd_detour, 0.0);  // the default
  Scenario without = with;
  without.opinion.crowd_detour = 0.0;
  const Summary a = run(with).summary, b = run(without).summary;
  for (const Summary* s : {&a, &b}) {
    EXPECT_EQ(s->safety_violations, 0);
    for (const AircraftSummary& x : s->aircraft) EXPECT_TRUE(x.arrived) << x.name;
  }
  // The makespan of `sidestep crowds` (NaN, so failing, if anyone never arrived).
  EXPECT_LT(crowd_row("with", with, a, 0.0).makespan_ratio,
            0.95 * crowd_row("without", without, b, 0.0).makespan_ratio);
}

// The fraction of steps on which the aircraft within 15 m of the centre turn the crowd
// counter-clockwise about it (summed angular momentum x vy - y vx > 0).
double counter_clockwise_share(const Scenario& s, int steps) {
  State st = initial_state(s);
  StepWork w;
  int positive = 0, counted = 0;
  for (int k = 0; k < steps; ++k) {
    step(s, st, w);
    double spin = 0.0;
    for (std::size_t i = 0; i < st.x.size(); ++i)
      if (!st.arrived[i] && std::hypot(st.x[i], st.y[i]) < 15.0)
        spin += st.x[i] * st.vy[i] - st.y[i] * st.vx[i];
    if (spin != 0.0) ++counted, positive += spin > 0.0 ? 1 : 0;
  }
  return counted > 1000 ? static_cast<double>(positive) / counted : 0.0;
}

// Inside its conflict, a ring that keeps right circulates counter-clockwise about the
// centre (a roundabout; measured: every step); without the rule the sign changes
// (measured: 73 % of steps counter-clockwise, 46 % when the crowd also keeps the
// paper's a of E8, opinion.crowd_self_weight = 1).
TEST(KeepRight, TheRingCirculatesCounterClockwise) {
  const Scenario s = testing::shipped("crowds/ring-32.toml");  // centred on the origin
  Scenario without = s;
  without.opinion.crowd_detour = 0.0;
  EXPECT_GT(counter_clockwise_share(s, 12000), 0.9);
  EXPECT_LT(counter_clockwise_share(without, 12000), 0.8);
}

}  // namespace
}  // namespace sidestep
