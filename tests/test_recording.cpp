// The recording of a run: sampled on the interval grid, ending on the final state.
#include <gtest/gtest.h>

#include <cmath>

#include "core/aircraft_order.h"
#include "core/generators.h"
#include "core/recording.h"
#include "core/run.h"
#include "core/scenario_io.h"

namespace sidestep {
namespace {

Scenario blocking() {
  const ScenarioLoad load = load_scenario_file(SIDESTEP_SCENARIOS "/blocking.toml");
  EXPECT_TRUE(load.ok()) << load.error;
  return load.scenario;
}

TEST(Recording, SamplesEveryIntervalAndEndsOnTheFinalState) {
  const Scenario s = blocking();
  const RecordedRun rec = record_run(s, 0.5);
  const RunResult plain = run(s);
  const Recording& r = rec.recording;
  ASSERT_GE(r.frames(), 3u);
  EXPECT_EQ(r.aircraft, s.aircraft.size());
  EXPECT_EQ(r.x.size(), r.frames() * r.aircraft);
  EXPECT_EQ(r.pair_begin.size(), r.frames() + 1);
  for (std::size_t f = 0; f + 1 < r.frames(); ++f)  // the grid k * 0.5 s
    EXPECT_NEAR(r.time[f], 0.5 * static_cast<double>(f), 1e-9) << f;
  EXPECT_DOUBLE_EQ(r.end_time(), plain.final_state.time);
  for (std::size_t i = 0; i < r.aircraft; ++i) {
    EXPECT_FLOAT_EQ(r.x[r.at(r.frames() - 1, i)], static_cast<float>(plain.final_state.x[i]));
    EXPECT_EQ(r.mode[r.at(r.frames() - 1, i)], Mode::arrived);
  }
  EXPECT_EQ(rec.summary.steps, plain.summary.steps);  // recording does not change the run
}

// record_run calls its observer only for the steps a frame is due at (StepWanted): the
// same recording as a Recorder that looks at every step, here for a crowd stepped in
// another order than its file's (4,096 aircraft or more), whose skipped steps are not
// translated.
TEST(Recording, ObservingOnlyTheDueStepsRecordsTheSameFrames) {
  Scenario crowd = in_random_order(benchmark_crowd(4500, 2), 17);
  crowd.sim.duration = 0.6;  // s
  ASSERT_FALSE(spatial_order(crowd).identity()) << "the crowd must be stepped reordered";
  for (const Scenario& s : {blocking(), crowd}) {
    Recorder every(s, 0.1);
    long observed = 0;
    const RunResult r = run(s, [&](const State& before, const StepOutput& o) {
      ++observed;
      every.observe(before, o);
    });
    every.finish(r.final_state);
    const RecordedRun due = record_run(s, 0.1);
    const Recording &a = every.recording(), &b = due.recording;
    ASSERT_EQ(a.frames(), b.frames());
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.heading, b.heading);
    EXPECT_EQ(a.safe, b.safe);
    EXPECT_EQ(a.opinion, b.opinion);
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_EQ(a.pair_begin, b.pair_begin);
    ASSERT_EQ(a.pairs.size(), b.pairs.size());
    for (std::size_t k = 0; k < a.pairs.size(); ++k) {
      EXPECT_EQ(a.pairs[k].i, b.pairs[k].i);
      EXPECT_EQ(a.pairs[k].j, b.pairs[k].j);
      EXPECT_EQ(a.pairs[k].z_i, b.pairs[k].z_i);
    }
    EXPECT_EQ(observed, r.summary.steps);
  }
}

TEST(Recording, RunCallsTheObserverOnlyForWantedSteps) {
  const Scenario s = blocking();
  std::vector<std::int64_t> seen;
  run(s, [&](const State& before, const StepOutput&) { seen.push_back(before.step); }, 1, {},
      [](std::int64_t step, double) { return step % 7 == 0; });
  ASSERT_GT(seen.size(), 3u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 7 * static_cast<std::int64_t>(k));
}

TEST(Recording, FrameAtPicksTheLastFrameNotAfterT) {
  const RecordedRun rec = record_run(blocking(), 1.0);
  const Recording& r = rec.recording;
  EXPECT_EQ(r.frame_at(-1.0), 0u);
  EXPECT_EQ(r.frame_at(0.0), 0u);
  EXPECT_EQ(r.frame_at(2.5), 2u);
  EXPECT_EQ(r.frame_at(3.0), 3u);
  EXPECT_EQ(r.frame_at(1e9), r.frames() - 1);
}

TEST(Recording, PairsCarryArcsAndActiveOpinions) {
  const RecordedRun rec = record_run(blocking(), 0.1);
  const Recording& r = rec.recording;
  bool active = false, arc = false;
  for (const RecordedPair& p : r.pairs) {
    active = active || p.opinion_active;
    arc = arc || p.arc_i.half_width > 0.0;
    EXPECT_LT(p.i, p.j);
  }
  EXPECT_TRUE(active) << "the opinions never became active in the blocking encounter";
  EXPECT_TRUE(arc);
}

}  // namespace
}  // namespace sidestep
