// The recording of a run: sampled on the interval grid, ending on the final state.
#include <gtest/gtest.h>

#include <cmath>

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
