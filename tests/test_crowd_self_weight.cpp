// The crowd's self-weight (opinion.crowd_self_weight, docs/model.md "Many aircraft"):
// E8's a is the paper's one encounter at a time and crowd_self_weight while an
// aircraft has two or more unsafe arcs, so two-aircraft and eight-aircraft runs are
// the paper's model bit for bit, and crossing streams block for shorter spells.
#include <gtest/gtest.h>

#include "core/opinion.h"
#include "core/run.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

TEST(CrowdSelfWeight, TheCrowdValueActsFromTwoThreats) {
  OpinionParams p;
  p.self_weight = 1.0, p.crowd_self_weight = 0.25;
  EXPECT_EQ(self_weight_for(p, 0), 1.0);
  EXPECT_EQ(self_weight_for(p, 1), 1.0);  // one threat: the paper's E8
  EXPECT_EQ(self_weight_for(p, 2), 0.25);
  EXPECT_EQ(self_weight_for(p, 9), 0.25);
  // The paper's a passed explicitly is the paper's E8, bit for bit.
  EXPECT_EQ(opinion_rate(p, p.self_weight, 0.7, -0.3, 12.0, 0.1),
            opinion_rate(p, 0.7, -0.3, 12.0, 0.1));
}

// Encounters one at a time never have two unsafe arcs: the value changes nothing.
TEST(CrowdSelfWeight, EncountersOneAtATimeAreThePapersModel) {
  for (const char* file : {"symmetric.toml", "blocking.toml", "eight.toml"}) {
    Scenario paper = testing::shipped(file);
    paper.opinion.crowd_self_weight = paper.opinion.self_weight;
    Scenario rule = paper;
    rule.opinion.crowd_self_weight = -2.0;  // far from a: any use would show
    const Summary a = run(paper).summary, b = run(rule).summary;
    ASSERT_EQ(a.aircraft.size(), b.aircraft.size()) << file;
    for (std::size_t i = 0; i < a.aircraft.size(); ++i) {
      EXPECT_EQ(a.aircraft[i].flight_time, b.aircraft[i].flight_time) << file;
      EXPECT_EQ(a.aircraft[i].final_opinion, b.aircraft[i].final_opinion) << file;
    }
    EXPECT_EQ(a.min_separation, b.min_separation) << file;
  }
}

// Four crossing streams (docs/crowds.md, seed 1): with the paper's a in the crowd an
// opinion holds the side it took first while the encounter changes under it (measured
// longest blocking 1.43 s); with the default 0 it follows the estimate (0.75 s).
TEST(CrowdSelfWeight, CrossingStreamsBlockForShorterSpells) {
  const Scenario rule = testing::shipped("crowds/streams-4.toml");
  ASSERT_EQ(rule.opinion.crowd_self_weight, 0.0);  // the default
  Scenario paper = rule;
  paper.opinion.crowd_self_weight = paper.opinion.self_weight;
  const Summary a = run(rule).summary, b = run(paper).summary;
  for (const Summary* s : {&a, &b}) {
    EXPECT_EQ(s->safety_violations, 0);
    for (const AircraftSummary& x : s->aircraft) EXPECT_TRUE(x.arrived) << x.name;
  }
  EXPECT_LT(a.longest_blocking, 1.0);
  EXPECT_GT(b.longest_blocking, 1.0);
}

}  // namespace
}  // namespace sidestep
