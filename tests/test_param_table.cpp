// The one table of parameters (core/params.h): every key reads, writes back, checks and
// clamps as its row says; the documented key table is the generated one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/param_doc.h"
#include "core/param_io.h"
#include "core/param_table.h"
#include "core/run.h"
#include "core/scenario_check.h"
#include "core/scenario_io.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

using ::testing::HasSubstr;

// Aircraft i's (or the section's) value of p changed to another valid one, with digits
// that only an exact writer keeps.
void change(const Param& p, Scenario& s, std::size_t i) {
  const double lo = std::max(valid_range(p, s, i).lo, 0.0);
  std::visit(
      [&](auto field) {
        using Field = decltype(field);
        if constexpr (std::is_same_v<Field, double*>) *field = lo + 0.012345678901234567;
        else if constexpr (std::is_same_v<Field, std::optional<double>*>) *field = lo + 0.1234567890123;
        else if constexpr (std::is_same_v<Field, unsigned long long*>) *field = 9007199254740993ULL;
        else if constexpr (std::is_same_v<Field, bool*>) *field = !*field;
        else if constexpr (std::is_same_v<Field, std::string*>) *field = "quote \" back \\ line\nend";
        else if constexpr (std::is_same_v<Field, Vec2*>) (*field)[0] += 0.1234567890123, (*field)[1] -= 1e-7;
        else field.set(field.field, (field.get(field.field) + 1) % static_cast<int>(p.rule.choices.size()));
      },
      p.field(s, i));
}

TEST(ParamTable, EveryRowIsComplete) {
  std::set<std::string> keys;
  for (const Param& p : all_params()) {
    const std::string key = p.dotted();
    EXPECT_TRUE(keys.insert(key).second) << key << " twice";
    EXPECT_FALSE(p.help.empty()) << key;
    const bool number = p.kind == Kind::number || p.kind == Kind::optional_number || p.kind == Kind::point;
    EXPECT_EQ(number, !p.unit.empty()) << key << ": numbers, and only numbers, have a unit";
    if (p.kind == Kind::optional_number) {
      EXPECT_NE(p.rule.absent_value, nullptr) << key;
      EXPECT_FALSE(p.rule.absent_text.empty()) << key;
    }
    EXPECT_EQ(p.kind == Kind::choice, !p.rule.choices.empty()) << key;
    if (!p.rule.greater_than.empty()) {
      const auto other = find_param(p.rule.greater_than);
      ASSERT_TRUE(other) << key << " > " << p.rule.greater_than;
      EXPECT_EQ(other->param->kind, Kind::number) << key;
      EXPECT_EQ(other->param->section, p.section) << key;
    }
    const auto found = find_param(p.section == Section::aircraft ? p.dotted(3) : key);
    ASSERT_TRUE(found) << key;
    EXPECT_EQ(found->param, &p);
  }
  EXPECT_EQ(params_of(Section::aircraft).size(), 7u);
}

TEST(ParamTable, FindsKeysAndCoordinates) {
  const auto speed = find_param("aircraft.12.speed");
  ASSERT_TRUE(speed);
  EXPECT_EQ(speed->param->key, "speed");
  EXPECT_EQ(speed->aircraft, 12u);
  const auto y = find_param("aircraft.01.target_y");
  ASSERT_TRUE(y);
  EXPECT_EQ(y->component, 1);
  EXPECT_EQ(y->dotted(), "aircraft.1.target_y");
  EXPECT_EQ(find_param("model.radius")->param->section, Section::model);
  EXPECT_EQ(find_param("name")->param->section, Section::top);
  for (const char* bad : {"model.colour", "aircraft.x.speed", "aircraft.1.bias_x", "model.speed_x",
                          "sim", "aircraft.1", "a.b.c.d", "", "opinion."})
    EXPECT_FALSE(find_param(bad)) << bad;
}

TEST(ParamTable, EveryKeyWritesAndReadsBackExactly) {
  const Scenario base = testing::shipped("symmetric.toml");
  for (const Param& p : all_params()) {
    Scenario s = base;
    const std::size_t n = p.section == Section::aircraft ? s.aircraft.size() : 1;
    for (std::size_t i = 0; i < n; ++i) change(p, s, i);
    ASSERT_EQ(validate_scenario(s), "") << p.dotted();
    const std::string text = to_toml(s);
    const ScenarioLoad back = parse_scenario(text, "roundtrip.toml");
    ASSERT_TRUE(back.ok()) << p.dotted() << ": " << back.error << "\n" << text;
    for (const Param& q : all_params())
      for (std::size_t i = 0; i < (q.section == Section::aircraft ? s.aircraft.size() : 1); ++i)
        EXPECT_TRUE(same_value(q, s, back.scenario, i)) << "changed " << p.dotted() << ", read back " << q.dotted(i);
    EXPECT_EQ(to_toml(back.scenario), text);
    EXPECT_FALSE(same_value(p, s, base)) << p.dotted() << " did not change";
  }
}

TEST(ParamTable, InfinityAndAbsentValuesReadBack) {
  Scenario s = testing::shipped("symmetric.toml");
  s.model.heading_gain = 5.0, s.model.max_turn_rate = kInf, s.model.sensing_radius = kInf;
  s.aircraft[0].speed.reset(), s.aircraft[1].heading.reset();
  const ScenarioLoad back = parse_scenario(to_toml(s), "x.toml");
  ASSERT_TRUE(back.ok()) << back.error;
  for (const Param& p : all_params()) EXPECT_TRUE(same_value(p, s, back.scenario, 0)) << p.dotted();
  EXPECT_FALSE(back.scenario.aircraft[0].speed);
  EXPECT_TRUE(std::isinf(back.scenario.model.max_turn_rate));
}

// A drag clamps to valid_range: its ends keep the row's rule, one step beyond them breaks it.
TEST(ParamTable, TheEditorsRangeIsExactlyTheRule) {
  const Scenario base = testing::shipped("symmetric.toml");
  for (const Param& p : all_params()) {
    if (p.kind != Kind::number && p.kind != Kind::optional_number && p.kind != Kind::point) continue;
    const ValueRange range = valid_range(p, base, 0);
    const auto set = [&](double v) {
      Scenario s = base;
      std::visit(
          [&](auto field) {
            using Field = decltype(field);
            if constexpr (std::is_same_v<Field, double*> || std::is_same_v<Field, std::optional<double>*>)
              *field = v;
            else if constexpr (std::is_same_v<Field, Vec2*>) *field = {v, v};
          },
          p.field(s, 0));
      const auto problem = find_problem(s);
      return problem ? problem->key : std::string();
    };
    const std::string key = p.dotted(0);
    // (Other rules may still object: a radius of 1e308 m puts the starts in conflict.)
    EXPECT_NE(set(range.lo), key) << key << " at " << range.lo;
    EXPECT_NE(set(range.hi), key) << key << " at " << range.hi;
    EXPECT_EQ(set(std::nextafter(range.lo, -kInf)), key) << key << " below " << range.lo;
    if (range.hi < std::numeric_limits<double>::max()) {  // a bound above: one step beyond breaks it
      EXPECT_EQ(set(std::nextafter(range.hi, kInf)), key) << key << " above " << range.hi;
    }
    EXPECT_EQ(set(kInf) == key, !p.rule.inf_ok) << key << " at inf";
  }
}

TEST(ParamTable, RelationsFollowTheOtherValue) {
  Scenario s = testing::shipped("symmetric.toml");
  s.model.radius = 3.0;
  const Param& sensing = *find_param("model.sensing_radius")->param;
  EXPECT_EQ(valid_range(sensing, s).lo, std::nextafter(3.0, kInf));
  s.model.sensing_radius = 3.0;
  EXPECT_EQ(validate_scenario(s), "model.sensing_radius: must be larger than model.radius");
  // Bounds above follow their values too: no aircraft moves farther than r in one step.
  s.model.sensing_radius = kInf, s.sim.dt = 0.5;
  EXPECT_EQ(valid_range(*find_param("model.speed")->param, s).hi, 3.0 / 0.5);
  EXPECT_EQ(valid_range(*find_param("aircraft.1.speed")->param, s, 1).hi, 3.0 / 0.5);
  EXPECT_EQ(valid_range(*find_param("sim.dt")->param, s).hi, s.sim.duration);
  s.aircraft[1].speed = 6.5;
  EXPECT_EQ(validate_scenario(s), "aircraft.1.speed: must be at most model.radius / sim.dt = 6 (got 6.5)");
}

// The choice kind (an enum field named by strings, e.g. a future opinion.coupling):
// no row uses it yet, so a row made here runs it through the reader's and writer's
// conversions and the comparison.
enum class Coupling { pair, network };
constexpr std::string_view kCouplings[] = {"pair", "network"};
Coupling g_coupling = Coupling::pair;

const Param kCouplingRow{
    Section::opinion, "coupling", Kind::choice, "", rules::one_of(kCouplings), "test row",
    [](Scenario&, std::size_t) -> FieldRef {
      return ChoiceRefT<false>{&g_coupling,
                               [](const void* f) { return static_cast<int>(*static_cast<const Coupling*>(f)); },
                               [](void* f, int k) { *static_cast<Coupling*>(f) = static_cast<Coupling>(k); }};
    },
    [](const Scenario&, std::size_t) -> ConstFieldRef {
      return ChoiceRefT<true>{&g_coupling,
                              [](const void* f) { return static_cast<int>(*static_cast<const Coupling*>(f)); },
                              nullptr};
    }};

TEST(ParamTable, ChoicesReadAndWriteByName) {
  Scenario s;
  const toml::table t = toml::parse("a = \"network\"\nb = \"star\"\nc = 3\n");
  EXPECT_EQ(read_value(*t.get("a"), kCouplingRow.field(s, 0), kCouplings), "");
  EXPECT_EQ(g_coupling, Coupling::network);
  EXPECT_EQ(toml_value(kCouplingRow, kCouplingRow.const_field(s, 0)), "\"network\"");
  EXPECT_EQ(read_value(*t.get("b"), kCouplingRow.field(s, 0), kCouplings),
            "expected \"pair\" or \"network\"");
  EXPECT_EQ(read_value(*t.get("c"), kCouplingRow.field(s, 0), kCouplings),
            "expected \"pair\" or \"network\"");
  EXPECT_EQ(g_coupling, Coupling::network);
  EXPECT_TRUE(same_value(kCouplingRow, s, s));
  EXPECT_EQ(choice_list(std::span(kCouplings).first(1)), "\"pair\"");
}

// --set reaches every key, coordinates included, and names the option in errors.
TEST(ParamTable, OverridesSetCoordinates) {
  const std::string path = std::string(SIDESTEP_SCENARIOS) + "/symmetric.toml";
  const ScenarioLoad ok = load_scenario_file(path, {"aircraft.1.start_x=3.5", "aircraft.0.target_y=-2"});
  ASSERT_TRUE(ok.ok()) << ok.error;
  const Scenario file = testing::shipped("symmetric.toml");
  EXPECT_EQ(ok.scenario.aircraft[1].start, (Vec2{3.5, file.aircraft[1].start[1]}));
  EXPECT_EQ(ok.scenario.aircraft[0].target, (Vec2{file.aircraft[0].target[0], -2.0}));
  EXPECT_THAT(load_scenario_file(path, {"aircraft.0.start_x=nan"}).error,
              HasSubstr("--set aircraft.0.start_x=nan: aircraft.0.start: must be a finite number"));
  EXPECT_THAT(load_scenario_file(path, {"aircraft.0.start_x=far"}).error,
              HasSubstr("--set aircraft.0.start_x=far: aircraft.0.start: expected two numbers"));
  EXPECT_THAT(load_scenario_file(path, {"aircraft.0.start_z=1"}).error,
              HasSubstr("--set aircraft.0.start_z=1: aircraft.0.start_z: unknown key"));
  EXPECT_THAT(load_scenario_file(path, {"aircraft.1.opinion=maybe"}).error,
              HasSubstr("aircraft.1.opinion: expected true or false"));
  EXPECT_THAT(load_scenario_file(path, {"weather.wind=3"}).error,
              HasSubstr("--set weather.wind=3: weather: unknown key"));
}

TEST(ParamTable, KeysListTheTable) {
  const std::string md = params_markdown();
  EXPECT_THAT(md, HasSubstr("| `model.sensing_radius` | m | inf | > 0, > `model.radius` or `inf` |"));
  EXPECT_THAT(md, HasSubstr("| [[aircraft]] `speed` | m/s | model.speed | > 0"));
  EXPECT_THAT(md, HasSubstr("| [[aircraft]] `start` | [m, m] | required | -1e+06 to 1e+06 |"));
  EXPECT_THAT(md, HasSubstr("| `sim.seed` | integer | 1 | >= 0 |"));
  EXPECT_THAT(md, HasSubstr("| `sim.dt` | s | 0.01 | >= 1e-06, <= `sim.duration` |"));
  EXPECT_THAT(md, HasSubstr("| [[aircraft]] `speed` | m/s | model.speed | > 0, <= `model.radius / sim.dt` |"));
  EXPECT_THAT(md, HasSubstr("u = k1 / (\\|beta_dot\\| + k2)"));
  EXPECT_THAT(params_listing(), HasSubstr("[[aircraft]] opinion"));
}

// Regenerate with: build-dev/bin/sidestep keys --update docs/scenario-format.md
TEST(ParamTable, TheDocumentedKeyTableIsTheGeneratedOne) {
  std::ifstream in(std::string(SIDESTEP_DOCS) + "/scenario-format.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const auto part = generated_part(doc.str());
  ASSERT_TRUE(part) << "docs/scenario-format.md lacks the marker lines of the generated table";
  EXPECT_EQ(*part, params_markdown())
      << "docs/scenario-format.md differs from core/params.h: run "
         "`sidestep keys --update docs/scenario-format.md`";
  const auto replaced = with_generated_part("a\n" + std::string(kGeneratedBegin) + "\nold\n" +
                                                std::string(kGeneratedEnd) + "\nb\n",
                                            "new\n");
  EXPECT_EQ(replaced, "a\n" + std::string(kGeneratedBegin) + "\nnew\n" + std::string(kGeneratedEnd) + "\nb\n");
  EXPECT_FALSE(with_generated_part("no markers", "x"));
}

// The demonstration row: an aircraft with opinion = false flies the filter alone
// while the other keeps its opinions.
TEST(AircraftOpinion, ANonCooperativeAircraftFliesTheFilterAlone) {
  const Scenario s = testing::shipped("symmetric.toml", {"aircraft.1.opinion=false"});
  ASSERT_FALSE(s.aircraft[1].opinion);
  ASSERT_TRUE(s.aircraft[0].opinion);
  double strongest_other = 0.0;
  int steps = 0;
  const RunResult r = run(s, [&](const State& before, const StepOutput& w) {
    ++steps;
    EXPECT_EQ(w.commands.opinion[1], 0.0);
    EXPECT_EQ(w.commands.attention[1], 0.0);
    EXPECT_EQ(w.commands.nominal[1], w.commands.desired[1]);
    for (const PairState& p : before.pairs) EXPECT_EQ(p.z[p.i == 1 ? 0 : 1], 0.0);
    strongest_other = std::max(strongest_other, std::abs(w.commands.opinion[0]));
  });
  EXPECT_GT(steps, 100);
  EXPECT_GT(strongest_other, 0.1) << "aircraft 0 keeps its opinions";
  EXPECT_TRUE(r.summary.aircraft[0].arrived);
  EXPECT_GE(r.summary.min_separation, s.model.radius - s.model.separation_tolerance);
}

TEST(AircraftOpinion, AllTrueIsTheDefaultAndChangesNothing) {
  const Scenario s = testing::shipped("blocking.toml");
  const Scenario t = testing::shipped("blocking.toml", {"aircraft.0.opinion=true", "aircraft.1.opinion=true"});
  for (const AircraftDef& a : s.aircraft) EXPECT_TRUE(a.opinion);
  const RunResult a = run(s), b = run(t);
  EXPECT_EQ(a.final_state.x, b.final_state.x);
  EXPECT_EQ(a.final_state.heading, b.final_state.heading);
}

}  // namespace
}  // namespace sidestep
