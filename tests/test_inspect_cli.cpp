// `sidestep inspect`: the window of one aircraft's steps, the longest spell found and
// framed by a step on each side, its neighbours' lines of sight, and its errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "cli_fixture.h"

namespace sidestep::testing {
namespace {

using ::testing::HasSubstr;
using InspectCli = CliTest;

TEST_F(InspectCli, LongestFramesTheSpellThatRunReportsAndItsNeighbourBlocksIt) {
  const std::string blocking = scenarios + "/blocking.toml";
  const CliOutput run = sidestep("run " + blocking + " --no-opinion --quiet --json -");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  const int who = summary["longest_blocking_aircraft"];
  const double start = summary["longest_blocking_start"], spell = summary["longest_blocking"];
  const double dt = summary["dt"];
  ASSERT_GT(spell, 1.0);  // the filter alone blocks for seconds here

  const CliOutput o = sidestep("inspect " + blocking + " --no-opinion --longest --quiet --json " + path("rows.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("rows.json")));
  EXPECT_EQ(j["aircraft"], who);
  const nlohmann::json& rows = j["rows"];
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::lround(spell / dt)) + 2);
  EXPECT_NEAR(rows.front()["t"].get<double>(), start - dt, 1e-9);
  EXPECT_NE(rows.front()["mode"], "blocking");  // the step before the spell and the step after
  EXPECT_NE(rows.back()["mode"], "blocking");
  for (std::size_t r = 1; r + 1 < rows.size(); ++r) {
    ASSERT_EQ(rows[r]["mode"], "blocking") << r;
    const nlohmann::json& n = rows[r]["neighbours"];
    ASSERT_EQ(n.size(), 1u);  // two aircraft: the other, and it is the one that blocks
    EXPECT_TRUE(n[0]["covers_desired"].get<bool>());
    EXPECT_TRUE(n[0]["blocking"].get<bool>());
    EXPECT_LT(std::abs(n[0]["bearing_rate"].get<double>()), 0.05);
    // The free headings hold the safe heading the filter took.
    bool holds = false;
    for (const auto& f : rows[r]["free"]) {
      const double from = f[0], to = f[1], safe = rows[r]["safe"];
      if (from == -M_PI && to == M_PI) holds = true;  // every heading
      const double length = std::fmod(to - from + 4.0 * M_PI, 2.0 * M_PI);
      const double offset = std::fmod(safe - from + 4.0 * M_PI, 2.0 * M_PI);
      holds |= offset <= length + 1e-9 || offset >= 2.0 * M_PI - 1e-9;
    }
    EXPECT_TRUE(holds) << r;
  }
}

TEST_F(InspectCli, AWindowByTimeAsATableAndEveryKthStep) {
  const std::string blocking = scenarios + "/blocking.toml";
  const CliOutput o = sidestep("inspect " + blocking + " --aircraft 1 --time 5 --duration 0.05");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("t = 5.00 s  aircraft 1"));
  EXPECT_THAT(o.out, HasSubstr("t = 5.05 s  aircraft 1"));
  EXPECT_THAT(o.out, ::testing::Not(HasSubstr("t = 5.06 s")));
  EXPECT_THAT(o.out, HasSubstr("free headings:"));
  const CliOutput k = sidestep("inspect " + blocking + " --aircraft A2 --time 5 --duration 0.1 --every 5 --quiet --json -");
  ASSERT_EQ(k.code, 0) << k.err;
  const nlohmann::json rows = nlohmann::json::parse(k.out)["rows"];
  ASSERT_EQ(rows.size(), 3u);  // 5.00, 5.05, 5.10 s
  EXPECT_NEAR(rows[2]["t"].get<double>(), 5.1, 1e-9);
}

TEST_F(InspectCli, BadChoicesExitTwoNamingThem) {
  const std::string blocking = scenarios + "/blocking.toml";
  const CliOutput none = sidestep("inspect " + blocking + " --aircraft 7");
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.err, HasSubstr("--aircraft"));
  EXPECT_THAT(none.err, HasSubstr("blocking.toml has no aircraft '7'"));
  const CliOutput both = sidestep("inspect " + blocking + " --longest --time 3");
  EXPECT_EQ(both.code, 2);
  EXPECT_THAT(both.err, HasSubstr("--longest"));
  const CliOutput neither = sidestep("inspect " + blocking);
  EXPECT_EQ(neither.code, 2);
  EXPECT_THAT(neither.err, HasSubstr("--aircraft"));
  const CliOutput many = sidestep("inspect " + blocking + " --aircraft 0 --duration 1000");
  EXPECT_EQ(many.code, 2);
  EXPECT_THAT(many.err, HasSubstr("10000 rows"));
  const CliOutput zero = sidestep("inspect " + blocking + " --aircraft 0 --every 0");
  EXPECT_EQ(zero.code, 2);
  EXPECT_THAT(zero.err, HasSubstr("--every"));
  EXPECT_FALSE(fs::exists(path("x.json")));
  const CliOutput bad_key = sidestep("inspect " + blocking + " --aircraft 0 --set model.nope=1 --json " + path("x.json"));
  EXPECT_EQ(bad_key.code, 2);
  EXPECT_THAT(bad_key.err, HasSubstr("model.nope"));
  EXPECT_FALSE(fs::exists(path("x.json")));  // nothing half-written
}

}  // namespace
}  // namespace sidestep::testing
