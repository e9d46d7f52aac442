// Def. 1's spells with short breaks bridged (core/bridged_spells.h): known answers on a
// made-up row of modes, and on a real flight gap 0 gives the summary's spells.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/bridged_spells.h"
#include "core/run.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

// The longest bridged spell of one aircraft whose modes, step by step, are `blocked`
// (1: blocking, 0: avoiding), at dt = 1 s.
double longest_of(const std::vector<int>& blocked, std::int64_t gap_steps) {
  BridgedSpells b = bridged_spells(1, gap_steps);
  for (int on : blocked) add_step(b, {on ? Mode::blocking : Mode::avoiding}, 1.0);
  return b.longest[0];
}

TEST(BridgedSpells, BreaksJoinSpellsFromTheirFirstBlockedStepToTheirLast) {
  const std::vector<int> row = {1, 1, 0, 1, 0, 0, 1, 1, 1};
  EXPECT_EQ(longest_of(row, 0), 3.0);  // unbroken: the last three
  EXPECT_EQ(longest_of(row, 1), 4.0);  // 1 1 0 1; the break of two ends it
  EXPECT_EQ(longest_of(row, 2), 9.0);  // all of it
  EXPECT_EQ(longest_of({0, 0, 1}, 5), 1.0);  // leading breaks count nothing
  EXPECT_EQ(longest_of({1, 0, 0}, 5), 1.0);  // nor trailing ones
  EXPECT_EQ(longest_of({0, 0, 0}, 5), 0.0);
}

TEST(BridgedSpells, GapStepsAreTheNearestWholeSteps) {
  EXPECT_EQ(bridge_steps(0.05, 0.01), 5);
  EXPECT_EQ(bridge_steps(0.2, 0.01), 20);
  EXPECT_EQ(bridge_steps(0.004, 0.01), 0);
  EXPECT_EQ(bridge_steps(0.0, 0.01), 0);
  EXPECT_EQ(bridge_steps(0.145, 0.01), 15);  // 14.499999999999998 steps: the script's 15 too
}

TEST(BridgedSpells, WithoutBridgingTheyAreTheSummarysSpellsAndBridgingNeverShortensOne) {
  const Scenario s = testing::shipped("crowds/ring-8.toml", {"opinion.enabled=false"});
  BridgedSpells none = bridged_spells(s.aircraft.size(), 0);
  BridgedSpells some = bridged_spells(s.aircraft.size(), 5);
  const RunResult r = run(s, [&](const State&, const StepOutput& out) {
    add_step(none, out.commands.mode, s.sim.dt), add_step(some, out.commands.mode, s.sim.dt);
  });
  ASSERT_GT(r.summary.longest_blocking, 1.0);  // the filter alone blocks 3.36 s here
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    EXPECT_EQ(none.longest[i], r.summary.aircraft[i].longest_blocking) << "aircraft " << i;  // bit for bit
    EXPECT_GE(some.longest[i], none.longest[i]) << "aircraft " << i;
  }
  // Its longest spell flickers: with breaks of 5 steps bridged it is 3.59 s, not 3.36 s.
  EXPECT_GT(*std::max_element(some.longest.begin(), some.longest.end()), r.summary.longest_blocking + 0.1);
}

}  // namespace
}  // namespace sidestep
