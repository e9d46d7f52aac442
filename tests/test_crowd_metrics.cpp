// The crowd metrics of the summary (longest blocking spell, distinct pairs that lost
// separation) and the rows of `sidestep crowds` (core/crowd_table.h), on hand-made
// steps where the answer is known, and the small shipped crowd cases flown whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/crowd_table.h"
#include "core/metrics.h"
#include "core/run.h"
#include "core/summary_json.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

Scenario three_aircraft() {
  Scenario s = default_scenario();
  for (int i = 0; i < 3; ++i) {
    AircraftDef a = default_aircraft(static_cast<std::size_t>(i));
    a.start = {10.0 * i, 0.0}, a.target = {10.0 * i, 20.0};
    s.aircraft.push_back(a);
  }
  return s;
}

StepOutput step_with(std::vector<Mode> modes, std::vector<AircraftPair> pairs,
                     std::vector<double> distance) {
  StepOutput out;
  out.commands.mode = modes;
  out.commands.opinion.assign(modes.size(), 0.0);
  out.pair.aircraft = pairs;
  out.pair.command.resize(distance.size());
  for (std::size_t k = 0; k < distance.size(); ++k) out.pair.command[k].distance = distance[k];
  out.min_distance = distance.empty() ? kInf : *std::min_element(distance.begin(), distance.end());
  return out;
}

TEST(CrowdMetrics, LongestBlockingIsTheLongestUnbrokenSpell) {
  const Scenario s = three_aircraft();
  Summary sum = start_summary(s);
  const Mode c = Mode::cruising, b = Mode::blocking, a = Mode::avoiding;
  // Aircraft 0: 3 steps blocking, 1 avoiding, 2 blocking; aircraft 1: 4 blocking, then arrives.
  const std::vector<std::vector<Mode>> steps = {{b, b, c}, {b, b, c}, {b, b, c}, {a, b, c},
                                                {b, Mode::arrived, c}, {b, Mode::arrived, c}};
  for (const auto& m : steps) accumulate(s, step_with(m, {}, {}), sum);
  EXPECT_NEAR(sum.aircraft[0].longest_blocking, 3 * s.sim.dt, 1e-12);
  EXPECT_NEAR(sum.aircraft[1].longest_blocking, 4 * s.sim.dt, 1e-12);
  EXPECT_EQ(sum.aircraft[2].longest_blocking, 0.0);
  EXPECT_NEAR(sum.longest_blocking, 4 * s.sim.dt, 1e-12);
  EXPECT_NEAR(sum.aircraft[0].time_blocking, 5 * s.sim.dt, 1e-12);  // the total counts both spells
  // Where each longest spell began, and whose is the run's: aircraft 0's at step 0,
  // aircraft 1's also at step 0, and aircraft 1 reached the run's longest first.
  ASSERT_TRUE(sum.aircraft[0].longest_blocking_start.has_value());
  EXPECT_EQ(*sum.aircraft[0].longest_blocking_start, 0.0);
  EXPECT_EQ(*sum.aircraft[1].longest_blocking_start, 0.0);
  EXPECT_FALSE(sum.aircraft[2].longest_blocking_start.has_value());
  EXPECT_EQ(longest_spell_aircraft(sum), 1);
}

TEST(CrowdMetrics, TheLongestSpellStartsWhereItsFirstStepIsAndTheFirstOfEqualSpellsCounts) {
  const Scenario s = three_aircraft();
  Summary sum = start_summary(s);
  const Mode c = Mode::cruising, b = Mode::blocking;
  // Aircraft 0: a spell of 2 at step 1, one of 3 at step 4, one of 3 at step 8.
  // Aircraft 2: a spell of 3 at step 6, equal to aircraft 0's but reached later.
  const std::vector<std::vector<Mode>> steps = {{c, c, c}, {b, c, c}, {b, c, c}, {c, c, c},
                                                {b, c, c}, {b, c, c}, {b, c, b}, {c, c, b},
                                                {b, c, b}, {b, c, c}, {b, c, c}, {c, c, c}};
  for (const auto& m : steps) accumulate(s, step_with(m, {}, {}), sum);
  const double dt = s.sim.dt;
  EXPECT_NEAR(sum.aircraft[0].longest_blocking, 3 * dt, 1e-12);
  EXPECT_NEAR(*sum.aircraft[0].longest_blocking_start, 4 * dt, 1e-12);
  EXPECT_NEAR(*sum.aircraft[2].longest_blocking_start, 6 * dt, 1e-12);
  EXPECT_EQ(longest_spell_aircraft(sum), 0);  // equal to aircraft 2's, and earlier
  const nlohmann::json j = outputs::summary_json(sum);
  EXPECT_EQ(j["longest_blocking_aircraft"], 0);
  EXPECT_NEAR(j["longest_blocking_start"].get<double>(), 4 * dt, 1e-12);
  EXPECT_TRUE(j["aircraft"][1]["longest_blocking_start"].is_null());
  const CrowdRow r = crowd_row("three", s, sum, 1.0);
  EXPECT_EQ(r.longest_blocking_aircraft, 0);
  EXPECT_NEAR(r.longest_blocking_start, 4 * dt, 1e-12);
}

TEST(CrowdMetrics, EqualSpellsBegunTogetherNameTheLowestId) {
  const Scenario s = three_aircraft();
  Summary sum = start_summary(s);
  const Mode c = Mode::cruising, b = Mode::blocking;
  for (const auto& m : std::vector<std::vector<Mode>>{{c, b, b}, {c, b, b}, {c, c, c}})
    accumulate(s, step_with(m, {}, {}), sum);
  EXPECT_EQ(longest_spell_aircraft(sum), 1);
  sum.aircraft[1].longest_blocking_start = 0.5;  // aircraft 2's began first now
  EXPECT_EQ(longest_spell_aircraft(sum), 2);
  EXPECT_EQ(longest_spell_aircraft(start_summary(s)), -1);  // nobody blocked
}

TEST(CrowdMetrics, LostPairsAreCountedOnceEach) {
  const Scenario s = three_aircraft();  // radius 1 m, tolerance 0.01 m
  Summary sum = start_summary(s);
  const std::vector<Mode> m(3, Mode::avoiding);
  accumulate(s, step_with(m, {{0, 1}, {1, 2}}, {0.95, 2.0}), sum);   // (0, 1) too close
  accumulate(s, step_with(m, {{0, 1}, {1, 2}}, {0.90, 0.985}), sum);  // both
  accumulate(s, step_with(m, {{0, 1}, {1, 2}}, {0.995, 0.5}), sum);   // (0, 1) within tolerance
  accumulate(s, step_with(m, {{0, 1}}, {1.5}), sum);
  EXPECT_EQ(sum.safety_violations, 3);
  ASSERT_EQ(sum.lost_pairs.size(), 2u);
  EXPECT_EQ(sum.lost_pairs[0], AircraftPair(0, 1));
  EXPECT_EQ(sum.lost_pairs[1], AircraftPair(1, 2));
}

TEST(CrowdTable, RowFromASummary) {
  Scenario s = three_aircraft();  // straight lines of 20 m at 1 m/s
  s.aircraft[2].speed = 2.0;      // 10 s straight
  Summary sum = start_summary(s);
  sum.steps = 3000;
  sum.aircraft[0].flight_time = 22.0, sum.aircraft[1].flight_time = 30.0;
  sum.aircraft[2].flight_time = 12.0;
  const CrowdRow r = crowd_row("three", s, sum, 0.9);
  EXPECT_EQ(r.arrived, 3);
  EXPECT_DOUBLE_EQ(r.makespan_ratio, 30.0 / 20.0);  // the last arrival over the longest straight time
  EXPECT_DOUBLE_EQ(r.mean_flight_ratio, (1.1 + 1.5 + 1.2) / 3.0);
  EXPECT_DOUBLE_EQ(r.ns_per_aircraft_step, 0.9e9 / 9000.0);
  sum.aircraft[1].flight_time.reset();  // one never arrives: no makespan
  const CrowdRow jammed = crowd_row("three", s, sum, 0.9);
  EXPECT_EQ(jammed.arrived, 2);
  EXPECT_TRUE(std::isnan(jammed.makespan_ratio));
  EXPECT_DOUBLE_EQ(jammed.mean_flight_ratio, (1.1 + 1.2) / 2.0);
  EXPECT_NE(crowd_table_text({jammed}).find("2/3"), std::string::npos);
  EXPECT_TRUE(crowd_rows_json({jammed})["rows"][0]["makespan_ratio"].is_null());
}

TEST(CrowdTable, CountsTheAircraftWhoseLongestSpellReachesOneSecond) {
  const Scenario s = three_aircraft();
  Summary sum = start_summary(s);
  double ten_steps = 0.0;  // 1 s as the summary sums it at dt = 0.1 s: 0.9999999999999999
  for (int k = 0; k < 10; ++k) ten_steps += 0.1;
  sum.aircraft[0].longest_blocking = 0.99;
  sum.aircraft[1].longest_blocking = ten_steps;
  sum.aircraft[2].longest_blocking = 1.5;
  EXPECT_EQ(crowd_row("three", s, sum, 1.0).aircraft_blocking_1s, 2);
  sum.aircraft[1].longest_blocking = ten_steps - 0.1;
  const CrowdRow r = crowd_row("three", s, sum, 1.0);
  EXPECT_EQ(r.aircraft_blocking_1s, 1);
  EXPECT_EQ(crowd_rows_json({r})["rows"][0]["aircraft_blocking_1s"], 1);
}

TEST(CrowdTable, TheSeedSummaryGivesRangesTheLongestSpellsSeedAndTheRunsOverOneSecond) {
  const std::string name = "c";
  std::vector<CrowdRow> rows(3);
  const double nan = std::nan("");
  const double makespan[] = {1.2, nan, 1.4}, spell[] = {0.5, 1.5, 0.9}, closest[] = {1.2, 1.1, 1.3};
  for (int k = 0; k < 3; ++k) {
    CrowdRow& r = rows[static_cast<std::size_t>(k)];
    r.case_name = name;
    r.seed = static_cast<unsigned long long>(k + 4), r.aircraft = 10;
    r.arrived = k == 1 ? 9 : 10, r.makespan_ratio = makespan[k], r.mean_flight_ratio = 1.1;
    r.longest_blocking = spell[k], r.aircraft_blocking_1s = spell[k] >= 1.0 ? 2 : 0;
    r.loss_steps = k, r.closest = closest[k];
  }
  const std::string text = crowd_seed_summary_text(rows);
  EXPECT_NE(text.find("3 runs: 2 arrived whole, makespan 1.200-1.400x and -, mean flight "
                      "1.100-1.100x, loss steps at most 2, closest 1.100 m, longest blocking "
                      "0.50-1.50 s (seed 5), 1 of 3 with a spell >= 1 s"),
            std::string::npos)
      << text;
  EXPECT_NE(crowd_table_text(rows).find("seed"), std::string::npos);
  rows.resize(1);  // one seed: no summary, no seed column
  EXPECT_EQ(crowd_seed_summary_text(rows), "");
  EXPECT_EQ(crowd_table_text(rows).find("seed"), std::string::npos);
}

// The small cases of the benchmark set, flown whole with opinions: everyone arrives
// and no pair comes closer than the radius (docs/crowds.md has every case).
TEST(CrowdCases, SmallCasesArriveAndKeepSeparation) {
  for (const char* file : {"crowds/ring-8.toml", "crowds/ring-32.toml", "crowds/merge.toml",
                           "crowds/streams-2.toml"}) {
    const Summary r = run(testing::shipped(file)).summary;
    EXPECT_EQ(r.safety_violations, 0) << file;
    EXPECT_TRUE(r.lost_pairs.empty()) << file;
    for (const AircraftSummary& a : r.aircraft) EXPECT_TRUE(a.arrived) << file << " " << a.name;
  }
}

}  // namespace
}  // namespace sidestep
