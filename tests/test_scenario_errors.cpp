// Every scenario error path names the file, the line and the key.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "core/scenario_io.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

using ::testing::HasSubstr;
using testing::error_of;

const char* kGood = R"(name = "t"
[sim]
dt = 0.01
[model]
radius = 1.0
[[aircraft]]
start = [-10.0, 0.0]
target = [10.0, 0.0]
[[aircraft]]
start = [0.0, -10.0]
target = [0.0, 10.0]
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioErrors, TheGoodFileLoadsWithDefaults) {
  const ScenarioLoad load = parse_scenario(kGood, "good.toml");
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.scenario.aircraft.size(), 2u);
  EXPECT_EQ(load.scenario.aircraft[1].name, "A2");
  EXPECT_EQ(load.scenario.opinion.other_weight, 4.0);
  EXPECT_TRUE(std::isinf(load.scenario.model.heading_gain));
}

TEST(ScenarioErrors, UnknownKeysAreNamedWithTheirLine) {
  EXPECT_THAT(error_of(replaced(kGood, "dt = 0.01", "dt = 0.01\nstep = 2")),
              HasSubstr("bad.toml:4: sim.step: unknown key"));
  EXPECT_THAT(error_of(std::string(kGood) + "[weather]\nwind = 1\n"),
              HasSubstr("bad.toml:12: weather: unknown key"));
  EXPECT_THAT(error_of(replaced(kGood, "target = [10.0, 0.0]", "target = [10.0, 0.0]\nmass = 3")),
              HasSubstr("bad.toml:9: aircraft.0.mass: unknown key"));
}

TEST(ScenarioErrors, WrongTypes) {
  EXPECT_THAT(error_of(replaced(kGood, "radius = 1.0", "radius = \"big\"")),
              HasSubstr("bad.toml:5: model.radius: expected a number"));
  EXPECT_THAT(error_of(replaced(kGood, "start = [-10.0, 0.0]", "start = [-10.0]")),
              HasSubstr("bad.toml:7: aircraft.0.start: expected two numbers"));
  EXPECT_THAT(error_of(replaced(kGood, "[sim]", "[opinion]\nenabled = 1\n[sim]")),
              HasSubstr("bad.toml:3: opinion.enabled: expected true or false"));
  EXPECT_THAT(error_of(replaced(kGood, "dt = 0.01", "dt = 0.01\nseed = -3")),
              HasSubstr("bad.toml:4: sim.seed: expected a non-negative integer"));
  EXPECT_THAT(error_of(replaced(kGood, "name = \"t\"", "name = 5")),
              HasSubstr("bad.toml:1: name: expected a string"));
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  EXPECT_THAT(error_of(replaced(kGood, "target = [0.0, 10.0]\n", "")),
              HasSubstr("bad.toml:9: aircraft.1.target: missing required key"));
}

TEST(ScenarioErrors, NonFiniteNumbers) {
  EXPECT_THAT(error_of(replaced(kGood, "radius = 1.0", "radius = nan")),
              HasSubstr("bad.toml:5: model.radius: must be a finite number"));
  EXPECT_THAT(error_of(replaced(kGood, "dt = 0.01", "dt = inf")),
              HasSubstr("bad.toml:3: sim.dt: must be a finite number"));
  EXPECT_THAT(error_of(replaced(kGood, "start = [-10.0, 0.0]", "start = [-inf, 0.0]")),
              HasSubstr("bad.toml:7: aircraft.0.start: must be a finite number"));
  // inf is the documented value of heading_gain (the paper's instantaneous heading).
  EXPECT_TRUE(parse_scenario(replaced(kGood, "radius = 1.0", "heading_gain = inf"), "x").ok());
}

TEST(ScenarioErrors, ImpossibleValues) {
  EXPECT_THAT(error_of(replaced(kGood, "radius = 1.0", "radius = 0.0")),
              HasSubstr("bad.toml:5: model.radius: must be > 0"));
  EXPECT_THAT(error_of(replaced(kGood, "radius = 1.0", "radius = -2")),
              HasSubstr("bad.toml:5: model.radius: must be > 0"));
  EXPECT_THAT(error_of(replaced(kGood, "dt = 0.01", "dt = 0")),
              HasSubstr("bad.toml:3: sim.dt: must be >= 1e-06 (got 0)"));
  EXPECT_THAT(error_of(replaced(kGood, "target = [10.0, 0.0]", "target = [-10.0, 0.0]")),
              HasSubstr("bad.toml:8: aircraft.0.target: must be farther than"));
  EXPECT_THAT(error_of(replaced(kGood, "start = [0.0, -10.0]", "start = [-10.0, 0.5]")),
              HasSubstr("bad.toml:10: aircraft.1.start: starts closer than model.radius"));
  const std::string one = std::string(kGood).substr(0, std::string(kGood).rfind("[[aircraft]]"));
  EXPECT_THAT(error_of(one), HasSubstr("aircraft: a scenario needs at least two aircraft"));
}

TEST(ScenarioErrors, SyntaxErrorsNameTheLine) {
  EXPECT_THAT(error_of(replaced(kGood, "radius = 1.0", "radius = = 1")),
              HasSubstr("bad.toml:5"));
}

TEST(ScenarioErrors, OverridesAreCheckedLikeTheFile) {
  EXPECT_THAT(error_of(kGood, {"model.radius=-1"}),
              HasSubstr("--set model.radius=-1: model.radius: must be > 0"));
  EXPECT_THAT(error_of(kGood, {"model.colour=3"}),
              HasSubstr("--set model.colour=3: model.colour: unknown key"));
  EXPECT_THAT(error_of(kGood, {"aircraft.7.bias=1"}), HasSubstr("aircraft.7: no such aircraft"));
  EXPECT_THAT(error_of(kGood, {"model.radius"}), HasSubstr("expected SECTION.KEY=VALUE"));
  EXPECT_THAT(error_of(kGood, {"model.speed=fast"}),
              HasSubstr("--set model.speed=fast: model.speed: expected a number"));
  const ScenarioLoad ok = parse_scenario(
      kGood, "good.toml", {"opinion.other_weight=2", "aircraft.1.bias=-10", "name=renamed"});
  ASSERT_TRUE(ok.ok()) << ok.error;
  EXPECT_EQ(ok.scenario.opinion.other_weight, 2.0);
  EXPECT_EQ(ok.scenario.aircraft[1].bias, -10.0);
  EXPECT_EQ(ok.scenario.name, "renamed");
}

TEST(ScenarioErrors, MissingFile) {
  const ScenarioLoad load = load_scenario_file("/nonexistent/x.toml");
  EXPECT_THAT(load.error, HasSubstr("/nonexistent/x.toml: cannot open"));
}

TEST(ScenarioFiles, WritingAndReadingBackIsExact) {
  for (const char* name : {"symmetric.toml", "blocking.toml", "biased.toml"}) {
    Scenario s = testing::shipped(name);
    s.aircraft[0].heading = 0.1234567890123;
    s.aircraft[1].speed = 1.1;
    s.aircraft[1].name = "quote \" and \\ back";
    const std::string text = to_toml(s);
    const ScenarioLoad back = parse_scenario(text, "roundtrip.toml");
    ASSERT_TRUE(back.ok()) << back.error;
    EXPECT_EQ(to_toml(back.scenario), text) << name;
    EXPECT_EQ(back.scenario.aircraft[0].heading, s.aircraft[0].heading);
    EXPECT_EQ(back.scenario.aircraft[1].name, s.aircraft[1].name);
  }
}

}  // namespace
}  // namespace sidestep
