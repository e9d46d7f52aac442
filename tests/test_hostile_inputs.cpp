// The minimal inputs of issue 11 (docs/reliability.md): each exits with a message
// naming the key, never a crash, undefined behaviour or minutes of work. Run under
// ASan + UBSan by scripts/test, where undefined behaviour fails the test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "core/generators.h"
#include "core/run.h"
#include "core/scenario_io.h"
#include "core/sweep.h"
#include "core/sweep_spec.h"
#include "core/toml_bounds.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::error_of;

// Two aircraft on lines 1-6; a test appends its tables below.
const std::string kPair = R"([[aircraft]]
start = [-10.0, 0.0]
target = [10.0, 0.0]
[[aircraft]]
start = [0.0, -10.0]
target = [0.0, 10.0]
)";

TEST(HostileInputs, IntegersADoubleCannotHoldAreReadNotThrown) {
  // toml++ refuses value<double>() of 2^53 + 1: it used to escape as bad_optional_access.
  const ScenarioLoad load = parse_scenario(kPair + "[model]\nspeed = 9007199254740993\n", "f.toml");
  EXPECT_THAT(load.error, HasSubstr("f.toml:8: model.speed: must be at most model.radius / sim.dt = 100 (got 9.0072e+15)"));
  EXPECT_THAT(error_of("[[aircraft]]\nstart = [9007199254740993, 0]\ntarget = [1, 1]\n" + kPair),
              HasSubstr("bad.toml:2: aircraft.0.start: must be from -1e+06 to 1e+06 (got 9.0072e+15)"));
  const SweepSpecLoad spec = parse_sweep_spec(
      kPair + "[sweep]\n[[sweep.aircraft]]\nid = 1\ntarget_x = [0, 9007199254740993]\n", "s.toml");
  EXPECT_THAT(spec.error, HasSubstr("s.toml:10: sweep.aircraft.0.target_x: must lie within 1e6 m"));
  // Representable big integers are still just numbers.
  EXPECT_TRUE(parse_scenario(kPair + "[sim]\nduration = 300\n", "f.toml").ok());
}

TEST(HostileInputs, KeysOfFiftyThousandPartsAreRefusedBeforeParsing) {
  std::string key = "a";
  for (int k = 0; k < 50000; ++k) key += ".a";
  EXPECT_THAT(error_of(kPair + key + " = 1\n"), HasSubstr("bad.toml:7: a dotted key of more than 64 parts"));
  EXPECT_THAT(error_of(kPair + "[" + key + "]\n"), HasSubstr("bad.toml:7: a dotted key"));
  EXPECT_THAT(error_of(kPair, {"model.speed={" + key + " = 1}"}),
              HasSubstr("--set model.speed={a.a"));
  // Dots in strings, comments and numbers are no key parts.
  const std::string dots(500, '.');
  EXPECT_TRUE(parse_scenario("name = \"" + dots + "\" # " + dots + "\n" + kPair, "f.toml").ok());
  EXPECT_EQ(toml_bound_problem("x = '''" + dots + "'''\ny = 1.5\n", "f"), "");
  EXPECT_EQ(toml_bound_problem(std::string(kMaxTomlBytes + 1, ' '), "f"),
            "f: the file is larger than 64 MiB");
}

TEST(HostileInputs, TableHeadersWithoutAKeyAreRefusedBeforeParsing) {
  // toml++ 3.3 assumes a key after '[': "[}" failed its assertion (the fuzz corpus).
  for (const char* header : {"[}", "[ }", "[[}", "[[ \t=", "[\n", "[+a]"})
    EXPECT_THAT(error_of(kPair + header), HasSubstr("bad.toml:7: a table header must start with a key"))
        << header;
  EXPECT_THAT(error_of(kPair, {"model.speed=1\n[}"}),
              HasSubstr("--set model.speed=1\n[}:2: a table header must start with a key"));
  // Arrays are no headers, and real headers pass.
  EXPECT_EQ(toml_bound_problem("x = [\n[+1, {a = 1}], ]\n[ \"quoted\" ]\n[[ a.b ]]\n[]\n", "f"), "");
  EXPECT_TRUE(parse_scenario(kPair, "f.toml", {"aircraft.0.start=[+1, 0]"}).ok());
}

TEST(HostileInputs, TimeStepsAndDurationsOutOfScaleAreErrorsWithTheRule) {
  EXPECT_THAT(error_of(kPair + "[sim]\ndt = 1e-12\n"), HasSubstr("bad.toml:8: sim.dt: must be >= 1e-06 (got 1e-12)"));
  EXPECT_THAT(error_of(kPair + "[sim]\ndt = 1e-300\n"), HasSubstr("sim.dt: must be >= 1e-06 (got 1e-300)"));
  EXPECT_THAT(error_of(kPair + "[sim]\ndt = 1e300\n"), HasSubstr("sim.dt: must be at most sim.duration = 200 (got 1e+300)"));
  EXPECT_THAT(error_of(kPair + "[sim]\nduration = 1e300\n"),
              HasSubstr("bad.toml:8: sim.duration: must be at most 1e12 x sim.dt = 1e+10 (got 1e+300)"));
  EXPECT_THAT(error_of(kPair + "[model]\nspeed = 1e308\n"), HasSubstr("model.speed: must be at most model.radius / sim.dt = 100 (got 1e+308)"));
  EXPECT_THAT(error_of(kPair + "speed = 200.0\n", {}), HasSubstr("bad.toml:7: aircraft.1.speed: must be at most model.radius / sim.dt = 100 (got 200)"));
  // Unchecked, the step count saturates instead of overflowing (it was 0 steps, exit 0).
  Scenario s = default_scenario();
  s.sim.duration = 1e300, s.sim.dt = 1e-300;
  EXPECT_EQ(max_steps(s), static_cast<std::int64_t>(9e18));
}

TEST(HostileInputs, EveryValueIsCheckedBeforeACrowdIsMade) {
  const std::string crowd = "[[generate]]\nkind = \"random\"\ncount = 10000000\nbox = [[0, 0], [1e5, 1e5]]\n";
  EXPECT_THAT(error_of("[sim]\ndt = -1\n" + crowd), HasSubstr("bad.toml:2: sim.dt: must be >= 1e-06 (got -1)"));
  EXPECT_THAT(error_of("[model]\nsensing_radius = -inf\n" + crowd),
              HasSubstr("bad.toml:2: model.sensing_radius: must be > 0 (got -inf)"));
  // 1e7 aircraft x 20,000 steps: refused on the count's line, before 32 s of placing them.
  EXPECT_THAT(error_of(crowd), HasSubstr("bad.toml:3: generate.0.count: one flight: 2e+11 aircraft-steps"));
  EXPECT_THAT(error_of(crowd), HasSubstr("--max-work 2e+11 allows it"));
  EXPECT_THAT(error_of(kPair + "[sim]\nduration = 1e7\ndt = 1e-3\n"),
              HasSubstr("bad.toml:8: sim.duration: one flight: 2e+10"));
  // More aircraft than a hexagonal packing holds fail without a try.
  EXPECT_THAT(error_of("[[generate]]\nkind = \"random\"\ncount = 1000000\nbox = [[0, 0], [100, 100]]\n"),
              HasSubstr("generate.0.count: cannot place this many aircraft min_distance apart in the box: even a hexagonal packing holds at most 3003"));
}

TEST(HostileInputs, BoxesAndRingsFarOutAreErrors) {
  for (const char* box : {"[[0, 0], [1e20, 1e20]]", "[[0, 0], [1e300, 1e300]]"})
    EXPECT_THAT(error_of(std::string("[[generate]]\nkind = \"random\"\ncount = 20\nbox = ") + box + "\n"),
                HasSubstr("bad.toml:4: generate.0.box: corners must lie within 1e6 m"));
  EXPECT_THAT(error_of("[[generate]]\nkind = \"ring\"\ncount = 20\nradius = 2e6\n"),
              HasSubstr("generate.0.radius: the ring must lie within 1e6 m"));
  // The generator itself stays defined for far-out boxes (UBSan: signed overflow).
  const std::vector<AircraftDef> far = random_crowd(3, {0.0, 0.0}, {1e20, 1e20}, 2.0, 1, "c");
  EXPECT_EQ(far.size(), 3u);
}

TEST(HostileInputs, MessagesNameTheirPlace) {
  EXPECT_THAT(error_of("[[aircraft]]\nstart = [0, 0]\ntarget = [5, 5]\n"),
              HasSubstr("bad.toml:1: aircraft: a scenario needs at least two aircraft (found 1)"));
  EXPECT_THAT(error_of("name = \"x\"\n"), HasSubstr("bad.toml:1: aircraft: a scenario needs at least two"));
  EXPECT_THAT(error_of(kPair, {"foo.bar=1"}), StartsWith("--set foo.bar=1: foo: unknown key"));
}

TEST(HostileInputs, ShardBlocksOfTheLargestRunCountDoNotOverflow) {
  const std::int64_t most = std::numeric_limits<std::int64_t>::max();
  const RunBlock second = shard_block(most, 2, 2);
  EXPECT_EQ(second.first, most / 2);
  EXPECT_EQ(second.last, most);
  EXPECT_EQ(shard_block(most, 1, 2).last, second.first);
  EXPECT_EQ(shard_block(10, 3, 4).first, 5);  // 10 * 2 / 4, as before
}

TEST(HostileInputs, SweepOverridesReachTheSweepTable) {
  const std::string spec = kPair + "[sweep]\nruns = 7\n";
  const SweepSpecLoad three = parse_sweep_spec(spec, "s.toml", {"sweep.runs=3", "sweep.seed=9"});
  ASSERT_TRUE(three.ok()) << three.error;
  EXPECT_EQ(three.spec.runs, 3);
  EXPECT_EQ(three.spec.seed, 9u);
  EXPECT_THAT(parse_sweep_spec(spec, "s.toml", {"sweep.bogus=3"}).error,
              StartsWith("--set sweep.bogus=3: sweep.bogus: unknown key"));
  EXPECT_THAT(parse_sweep_spec(spec, "s.toml", {"sweep.runs=0"}).error,
              StartsWith("--set sweep.runs=0: sweep.runs: expected an integer >= 1"));
}

}  // namespace
}  // namespace sidestep
