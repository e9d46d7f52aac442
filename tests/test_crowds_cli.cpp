// `sidestep crowds`: the table and its JSON rows, the case filter and its errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace sidestep::testing {
namespace {

using ::testing::HasSubstr;
using CrowdsCli = CliTest;

TEST_F(CrowdsCli, OneCaseBothModesIntoTheTableAndTheJson) {
  const CliOutput o = sidestep("crowds --only ring-8 --json " + path("rows.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("ring-8"));
  EXPECT_THAT(o.out, HasSubstr("8/8"));
  const nlohmann::json rows = nlohmann::json::parse(slurp(path("rows.json")))["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["name"], "ring-8");
  EXPECT_TRUE(rows[0]["opinion"].get<bool>());
  EXPECT_FALSE(rows[1]["opinion"].get<bool>());
  for (const auto& r : rows) {
    EXPECT_EQ(r["aircraft"], 8);
    EXPECT_EQ(r["arrived"], 8);
    EXPECT_GE(r["makespan_ratio"].get<double>(), 1.0);  // nobody beats the straight line
    EXPECT_GE(r["makespan_ratio"].get<double>(), r["mean_flight_ratio"].get<double>() - 0.5);
  }
  EXPECT_EQ(rows[0]["separation_losses"], 0);
  // The keys the command-line contract names for every row.
  for (const char* key : {"name", "aircraft", "arrived", "makespan_ratio", "mean_flight_ratio",
                          "separation_losses", "min_separation", "longest_blocking",
                          "infeasible_steps", "ns_per_aircraft_step", "wall_seconds"})
    for (const auto& r : rows) EXPECT_TRUE(r.contains(key)) << key;
  // Where the longest spell with opinions is, in the JSON and under the table.
  ASSERT_TRUE(rows[0]["longest_blocking_aircraft"].is_number());
  const int who = rows[0]["longest_blocking_aircraft"];
  EXPECT_GE(who, 0);
  EXPECT_LT(who, 8);
  EXPECT_GE(rows[0]["longest_blocking_start"].get<double>(), 0.0);
  for (const auto& r : rows) {  // at most everyone; none unless someone's spell reached 1 s
    EXPECT_LE(r["aircraft_blocking_1s"].get<int>(), 8);
    EXPECT_EQ(r["aircraft_blocking_1s"].get<int>() > 0, r["longest_blocking"].get<double>() >= 1.0 - 1e-9);
  }
  EXPECT_THAT(o.out, HasSubstr("aircraft " + std::to_string(who) + " from"));
  EXPECT_THAT(o.out, HasSubstr("sidestep inspect FILE --longest"));
}

TEST_F(CrowdsCli, SetReachesEveryCaseAndOpinionsOnlySkipsTheFilter) {
  const CliOutput a = sidestep("crowds --only ring-8,eight --opinions-only --quiet --json -");
  const CliOutput b = sidestep(
      "crowds --only ring-8,eight --opinions-only --quiet --json - --set opinion.estimate=heading");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const auto ra = nlohmann::json::parse(a.out)["rows"], rb = nlohmann::json::parse(b.out)["rows"];
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra[1]["name"], "eight");
  EXPECT_NE(ra[0]["mean_flight_ratio"], rb[0]["mean_flight_ratio"]);  // the override flew
}

TEST_F(CrowdsCli, BadOptionsExitTwoNamingThem) {
  const CliOutput unknown = sidestep("crowds --only ring-8,nope");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("'nope'"));
  const CliOutput bad_set = sidestep("crowds --only ring-8 --set opinion.bogus=1");
  EXPECT_EQ(bad_set.code, 2);
  EXPECT_THAT(bad_set.err, HasSubstr("opinion.bogus"));
  EXPECT_EQ(sidestep("crowds --json ''").code, 2);
  EXPECT_EQ(sidestep("crowds extra").code, 2);
  EXPECT_FALSE(fs::exists(path("rows.json")));
}

TEST_F(CrowdsCli, SeedsFlyEachCaseOncePerSeedAsSetWouldAndSummariseThem) {
  const CliOutput o =
      sidestep("crowds --only ring-8 --opinions-only --seeds 1-3 --json " + path("rows.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json rows = nlohmann::json::parse(slurp(path("rows.json")))["rows"];
  ASSERT_EQ(rows.size(), 3u);
  double longest = -1.0;
  int longest_seed = 0;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(rows[k]["seed"], k + 1);
    const CliOutput one = sidestep("crowds --only ring-8 --opinions-only --quiet --json - --set sim.seed=" +
                                   std::to_string(k + 1));
    ASSERT_EQ(one.code, 0) << one.err;
    nlohmann::json alone = nlohmann::json::parse(one.out)["rows"][0], got = rows[k];
    for (auto* r : {&alone, &got}) r->erase("wall_seconds"), r->erase("ns_per_aircraft_step");
    EXPECT_EQ(got, alone) << "seed " << k + 1;
    if (got["longest_blocking"].get<double>() > longest)
      longest = got["longest_blocking"], longest_seed = k + 1;
  }
  EXPECT_NE(rows[0]["makespan_ratio"], rows[1]["makespan_ratio"]);  // the seeds flew differently
  EXPECT_THAT(o.out, HasSubstr("over the seeds"));
  EXPECT_THAT(o.out, HasSubstr("ring-8      opinions 3 runs: 3 arrived whole"));
  EXPECT_THAT(o.out, HasSubstr(", seed " + std::to_string(longest_seed) + "  ("));
}

TEST_F(CrowdsCli, JobsFlyRunsAtOnceWithTheSameRowsInTheSameOrder) {
  const std::string cases = "crowds --only ring-8,merge,eight,ring-32 --seeds 1-2 --quiet --json - ";
  const CliOutput in_turn = sidestep(cases);
  const CliOutput at_once = sidestep(cases + "--jobs 3");
  ASSERT_EQ(in_turn.code, 0) << in_turn.err;
  ASSERT_EQ(at_once.code, 0) << at_once.err;
  nlohmann::json a = nlohmann::json::parse(in_turn.out)["rows"], b = nlohmann::json::parse(at_once.out)["rows"];
  ASSERT_EQ(a.size(), 16u);  // 4 cases x 2 seeds x 2 models
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k]["runs_at_once"], 1);
    EXPECT_EQ(b[k]["runs_at_once"], 3);
    for (auto* r : {&a[k], &b[k]})
      r->erase("wall_seconds"), r->erase("ns_per_aircraft_step"), r->erase("runs_at_once");
    EXPECT_EQ(a[k], b[k]) << "row " << k;
  }
  const CliOutput table = sidestep("crowds --only ring-8 --jobs 2");
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("measured with up to 2 runs at once"));
  EXPECT_THAT(sidestep("crowds --only ring-8").out, ::testing::Not(HasSubstr("runs at once")));
  const CliOutput bad = sidestep("crowds --only ring-8 --jobs 0");
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--jobs: must be at least 1"));
}

TEST_F(CrowdsCli, MergeGapAddsTheBridgedSpellsToTheTableAndTheJson) {
  const CliOutput o = sidestep("crowds --only ring-8 --merge-gap 0.05 --json " + path("rows.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("bridged"));
  const nlohmann::json rows = nlohmann::json::parse(slurp(path("rows.json")))["rows"];
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    EXPECT_DOUBLE_EQ(r["merge_gap"].get<double>(), 0.05);  // 5 steps of 0.01 s
    EXPECT_GE(r["longest_blocking_bridged"].get<double>(), r["longest_blocking"].get<double>());
    EXPECT_GE(r["aircraft_blocking_1s_bridged"].get<int>(), r["aircraft_blocking_1s"].get<int>());
  }
  // The filter alone's 3.36 s spell flickers: bridged it is longer (3.59 s).
  EXPECT_GT(rows[1]["longest_blocking_bridged"].get<double>(), rows[1]["longest_blocking"].get<double>() + 0.1);
  // Without the option the keys are there, null, and the table has no bridged columns.
  const CliOutput plain = sidestep("crowds --only ring-8 --opinions-only --json -");
  ASSERT_EQ(plain.code, 0) << plain.err;
  const std::size_t json_at = plain.out.find("{\n");  // the table, then the JSON
  ASSERT_NE(json_at, std::string::npos);
  const nlohmann::json row = nlohmann::json::parse(plain.out.substr(json_at))["rows"][0];
  EXPECT_TRUE(row["merge_gap"].is_null());
  EXPECT_TRUE(row["longest_blocking_bridged"].is_null());
  EXPECT_TRUE(row["aircraft_blocking_1s_bridged"].is_null());
  EXPECT_THAT(plain.out.substr(0, json_at), ::testing::Not(HasSubstr("bridged")));
  for (const char* bad : {"-0.1", "x", "nan", "inf", "0.05s"}) {
    const CliOutput e = sidestep(std::string("crowds --only ring-8 --merge-gap ") + bad);
    EXPECT_EQ(e.code, 2) << bad;
    EXPECT_THAT(e.err, HasSubstr("--merge-gap")) << bad;
    EXPECT_TRUE(e.out.empty()) << bad;  // nothing flew
  }
}

TEST_F(CrowdsCli, BadSeedListsExitTwoNamingTheOption) {
  for (const char* bad : {"3-1", "1,x", "1,1", "1-", "-2", "0-1000"}) {
    const CliOutput o = sidestep(std::string("crowds --only ring-8 --seeds ") + bad);
    EXPECT_EQ(o.code, 2) << bad;
    EXPECT_THAT(o.err, HasSubstr("--seeds")) << bad;
    EXPECT_TRUE(o.out.empty()) << bad;  // nothing flew
  }
  const CliOutput both = sidestep("crowds --only ring-8 --seeds 1-2 --set sim.seed=4");
  EXPECT_EQ(both.code, 2);
  EXPECT_THAT(both.err, HasSubstr("sim.seed"));
}

}  // namespace
}  // namespace sidestep::testing
