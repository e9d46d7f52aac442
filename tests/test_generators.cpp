// Crowd generators in scenario files, their error messages, and the start check.
#include <gtest/gtest.h>

#include <cmath>

#include "core/generators.h"
#include "core/scenario_check.h"
#include "core/scenario_io.h"

namespace sidestep {
namespace {

ScenarioLoad parse(const std::string& text) { return parse_scenario(text, "crowd.toml"); }

TEST(Generators, RingSwapsToTheOppositePoint) {
  const ScenarioLoad l = parse("[[generate]]\nkind = \"ring\"\ncount = 12\nradius = 50.0\ncenter = [5.0, -3.0]\n");
  ASSERT_TRUE(l.ok()) << l.error;
  ASSERT_EQ(l.scenario.aircraft.size(), 12u);
  for (const AircraftDef& a : l.scenario.aircraft) {
    EXPECT_NEAR(std::hypot(a.start[0] - 5.0, a.start[1] + 3.0), 50.0, 1e-9);
    EXPECT_NEAR(a.start[0] + a.target[0], 10.0, 1e-9);
    EXPECT_NEAR(a.start[1] + a.target[1], -6.0, 1e-9);
  }
  EXPECT_EQ(l.scenario.aircraft[0].name, "ring1");
  // No sensing radius given: the crowd gets 1.5 times the filter's reach.
  EXPECT_DOUBLE_EQ(l.scenario.model.sensing_radius, 1.5 * filter_reach(l.scenario.model, 1.0));
}

TEST(Generators, RandomCrowdIsDeterministicAndSpaced) {
  const std::string text =
      "[model]\nsensing_radius = 7.0\n[[aircraft]]\nstart = [-500.0, 0.0]\ntarget = [-400.0, 0.0]\n"
      "[[generate]]\nkind = \"random\"\ncount = 2000\nbox = [[0.0, 0.0], [500.0, 400.0]]\n"
      "min_distance = 4.0\nseed = 9\nname = \"C\"\n";
  const ScenarioLoad a = parse(text), b = parse(text);
  ASSERT_TRUE(a.ok()) << a.error;
  ASSERT_EQ(a.scenario.aircraft.size(), 2001u);
  EXPECT_EQ(a.scenario.model.sensing_radius, 7.0);  // given: kept
  EXPECT_EQ(a.scenario.aircraft[1].name, "C1");
  const auto& ac = a.scenario.aircraft;
  for (std::size_t i = 1; i < ac.size(); ++i) {
    EXPECT_EQ(ac[i].start, b.scenario.aircraft[i].start);
    EXPECT_EQ(ac[i].target, b.scenario.aircraft[i].target);
    ASSERT_TRUE(ac[i].start[0] >= 0.0 && ac[i].start[0] <= 500.0 && ac[i].target[1] <= 400.0);
    for (std::size_t j = 1; j < i; ++j) {
      ASSERT_GE(std::hypot(ac[i].start[0] - ac[j].start[0], ac[i].start[1] - ac[j].start[1]), 4.0);
      ASSERT_GE(std::hypot(ac[i].target[0] - ac[j].target[0], ac[i].target[1] - ac[j].target[1]), 4.0);
    }
  }
  const ScenarioLoad other = parse_scenario(
      text.substr(0, text.find("seed = 9")) + "seed = 10\nname = \"C\"\n", "crowd.toml");
  ASSERT_TRUE(other.ok()) << other.error;
  EXPECT_NE(other.scenario.aircraft[1].start, ac[1].start);
}

// Numbered along a Z-order curve of the starts: consecutive aircraft are neighbours in
// space (in draw order they would be about half the box apart).
TEST(Generators, RandomCrowdIsNumberedAlongItsStarts) {
  const auto crowd = random_crowd(10'000, {0.0, 0.0}, {1000.0, 1000.0}, 3.0, 4, "C");
  ASSERT_EQ(crowd.size(), 10'000u);
  double step = 0.0;
  for (std::size_t k = 1; k < crowd.size(); ++k)
    step += std::hypot(crowd[k].start[0] - crowd[k - 1].start[0], crowd[k].start[1] - crowd[k - 1].start[1]);
  EXPECT_LT(step / (crowd.size() - 1), 30.0);  // m; a random order: about 520 m
  EXPECT_EQ(crowd.front().name, "C1");
  EXPECT_EQ(crowd.back().name, "C10000");
  // The quarter of the box nearest the origin comes first.
  for (std::size_t k = 0; k < 2000; ++k)
    ASSERT_TRUE(crowd[k].start[0] < 500.0 && crowd[k].start[1] < 500.0) << k;
}

TEST(Generators, ErrorsNameFileLineAndKey) {
  struct Case { std::string text, expected; };
  const std::vector<Case> cases = {
      {"[[generate]]\nkind = \"ring\"\nradius = 5.0\n", "crowd.toml:1: generate.0.count: missing"},
      {"[[generate]]\nkind = \"ring\"\ncount = 0\nradius = 5.0\n", "crowd.toml:3: generate.0.count: expected an integer"},
      // The fuzzer's input: a float beyond int64 (toml++'s conversion was undefined).
      {"[[generate]]\nkind = \"ring\"\ncount = 111111111111111111140.0\nradius = 5.0\n", "crowd.toml:3: generate.0.count: expected an integer"},
      {"[[generate]]\nkind = \"ring\"\ncount = 8.0\nradius = 5.0\n", "crowd.toml:3: generate.0.count: expected an integer"},
      {"[[generate]]\nkind = \"ring\"\ncount = 2.5\nradius = 5.0\n", "crowd.toml:3: generate.0.count"},
      {"[[generate]]\nkind = \"spiral\"\ncount = 5\n", "crowd.toml:2: generate.0.kind: expected \"ring\" or \"random\""},
      {"[[generate]]\ncount = 5\n", "generate.0.kind"},
      {"[[generate]]\nkind = \"ring\"\ncount = 5\n", "crowd.toml:1: generate.0.radius: missing"},
      {"[[generate]]\nkind = \"ring\"\ncount = 5\nradius = -1.0\n", "crowd.toml:4: generate.0.radius: must be"},
      {"[[generate]]\nkind = \"ring\"\ncount = 5\nradius = 9.0\nbox = 1\n", "crowd.toml:5: generate.0.box: unknown key"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\n", "crowd.toml:1: generate.0.box: missing"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\nbox = [1, 2]\n", "crowd.toml:4: generate.0.box: expected two corners"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\nbox = [[0, 0], [\"a\", 1]]\n", "crowd.toml:4: generate.0.box: expected two corners"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\nbox = [[9, 0], [1, 10]]\n", "crowd.toml:4: generate.0.box: expected finite corners with x0 < x1"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\nbox = [[0, 0], [50, 50]]\nmin_distance = 0.5\n", "crowd.toml:5: generate.0.min_distance: must be"},
      {"[[generate]]\nkind = \"random\"\ncount = 500\nbox = [[0, 0], [20, 20]]\n", "crowd.toml:3: generate.0.count: cannot place"},
      {"[[generate]]\nkind = \"random\"\ncount = 5\nbox = [[0, 0], [50, 50]]\nseed = -2\n", "crowd.toml:5: generate.0.seed"},
      {"generate = 3\n", "crowd.toml:1: generate: expected [[generate]] tables"},
      // A ring too tight for the radius: the start check names the generated aircraft.
      {"[[generate]]\nkind = \"ring\"\ncount = 100\nradius = 10.0\n", "crowd.toml:1: aircraft.1.start: starts closer than model.radius to aircraft 0"},
  };
  for (const Case& c : cases) {
    const ScenarioLoad l = parse(c.text);
    EXPECT_FALSE(l.ok()) << c.text;
    EXPECT_NE(l.error.find(c.expected), std::string::npos) << "got: " << l.error << "\nfor:\n" << c.text;
  }
}

TEST(StartCheck, GridFindsTheSameFirstClashAsAllPairs) {
  Scenario s = benchmark_crowd(3000, 5);
  s.model.radius = 1.0;
  EXPECT_FALSE(find_problem(s).has_value());
  // Move aircraft 2000 onto 1500 and 2500 onto 700: the first clash is 2000 with 1500.
  s.aircraft[2000].start = {s.aircraft[1500].start[0] + 0.5, s.aircraft[1500].start[1]};
  s.aircraft[2500].start = {s.aircraft[700].start[0], s.aircraft[700].start[1] - 0.9};
  const auto p = find_problem(s);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "aircraft.2000.start");
  EXPECT_NE(p->what.find("aircraft 1500"), std::string::npos) << p->what;
}

// tests/bench/peers/sparse-N.toml time ORCA on the benchmark crowd (docs/scaling.md, "Beside
// ORCA on the sparse crowd"): the same starts and targets, bit for bit, and ORCA's 6.35 m.
TEST(Generators, ThePeersSparseCrowdFilesAreTheBenchmarkCrowd) {
  for (int count : {10000, 100000}) {
    const std::string file = std::string(SIDESTEP_SCENARIOS) + "/../tests/bench/peers/sparse-" +
                             std::to_string(count) + ".toml";
    const ScenarioLoad l = load_scenario_file(file);
    ASSERT_TRUE(l.ok()) << l.error;
    const Scenario bench = benchmark_crowd(count);
    ASSERT_EQ(l.scenario.aircraft.size(), bench.aircraft.size()) << file;
    for (std::size_t i = 0; i < bench.aircraft.size(); ++i) {
      ASSERT_EQ(l.scenario.aircraft[i].start, bench.aircraft[i].start) << file << " aircraft " << i;
      ASSERT_EQ(l.scenario.aircraft[i].target, bench.aircraft[i].target) << file << " aircraft " << i;
    }
    EXPECT_EQ(l.scenario.model.sensing_radius, 6.35) << file;
  }
}

}  // namespace
}  // namespace sidestep
