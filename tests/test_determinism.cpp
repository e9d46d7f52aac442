// Same file + same seed = bit-identical state; another seed gives another state.
#include <gtest/gtest.h>

#include "core/hash.h"
#include "core/run.h"
#include "core/simulation.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

Summary run_summary(const Scenario& s) { return run(s).summary; }

std::uint64_t hash_after(const Scenario& s, int steps) {
  State st = initial_state(s);
  StepWork work;
  for (int k = 0; k < steps; ++k) step(s, st, work);
  return state_hash(st);
}

TEST(Determinism, RerunsGiveTheSameStateHash) {
  for (const char* name : {"symmetric.toml", "blocking.toml", "biased.toml"}) {
    const Scenario s = testing::shipped(name);
    EXPECT_EQ(hash_after(s, 2500), hash_after(s, 2500)) << name;
  }
}

TEST(Determinism, FixedAircraftStepTheSameBitsAsCopiedEveryStep) {
  // fix_aircraft (what SteppedRun does) copies the aircraft's constants once.
  for (const char* name : {"eight.toml", "biased.toml"}) {
    Scenario s = testing::shipped(name);
    s.aircraft[1].speed = 1.4;  // per-aircraft speeds and flags are among the constants
    s.aircraft[0].opinion = false;
    State a = initial_state(s), b = a;
    StepWork copied, fixed;
    fix_aircraft(s, fixed);
    for (int k = 0; k < 2000; ++k) step(s, a, copied), step(s, b, fixed);
    EXPECT_EQ(state_hash(a), state_hash(b)) << name;
    Scenario other = s;  // and the constants do reach the state
    other.aircraft[1].speed = 1.2;
    State c = initial_state(s);
    StepWork fixed_other;
    fix_aircraft(other, fixed_other);
    for (int k = 0; k < 2000; ++k) step(s, c, fixed_other);
    EXPECT_NE(state_hash(c), state_hash(a)) << name;
  }
}

TEST(Determinism, AStepWorkThatSteppedOtherStatesStepsTheBitsOfAFreshOne) {
  // The editor keeps its StepWork when it rewinds to a keyframe and steps on from there
  // (app/editor/live_run.cpp). The step's next-state buffers (the pairs' and, with
  // network coupling, the aircraft's opinions) are swapped with the state's, so then
  // they hold another state's pairs when a step begins.
  for (const Coupling coupling : {Coupling::pair, Coupling::network}) {
    Scenario s = testing::shipped("crowds/ring-32.toml");
    s.opinion.coupling = coupling;
    State reference = initial_state(s), reused = reference;
    StepWork fresh, used;
    State other = initial_state(s);  // the same ring, 1500 steps ahead: other pairs
    for (int k = 0; k < 1500; ++k) step(s, other, used);
    std::size_t most_pairs = 0;
    for (int k = 0; k < 6000; ++k) {
      step(s, reference, fresh), step(s, reused, used);
      if (k % 500 == 0) step(s, other, used);  // a step of another state in between
      ASSERT_EQ(state_hash(reference), state_hash(reused)) << static_cast<int>(coupling) << " step " << k;
      most_pairs = std::max(most_pairs, reference.pairs.size());
    }
    EXPECT_GT(most_pairs, 32u);  // the ring met: pairs came and went
  }
}

TEST(Determinism, SeedsGiveDifferentStates) {
  Scenario a = testing::shipped("symmetric.toml"), b = a;
  b.sim.seed = a.sim.seed + 1;
  EXPECT_NE(hash_after(a, 2500), hash_after(b, 2500));
}

TEST(Determinism, AircraftOrderDoesNotChangeTheOutcome) {
  // Swapping the two aircraft swaps their trajectories exactly, noise included,
  // except that each keeps its own noise stream (stream = aircraft index).
  Scenario a = testing::shipped("blocking.toml");
  a.model.noise_std = 0.0;
  Scenario b = a;
  std::swap(b.aircraft[0], b.aircraft[1]);
  State sa = initial_state(a), sb = initial_state(b);
  StepWork wa, wb;
  for (int k = 0; k < 3000; ++k) step(a, sa, wa), step(b, sb, wb);
  EXPECT_EQ(sa.x[0], sb.x[1]);
  EXPECT_EQ(sa.y[0], sb.y[1]);
  EXPECT_EQ(sa.heading[1], sb.heading[0]);
}

TEST(Determinism, NoiseFreeAsymmetricCrossingIsInsensitiveToDt) {
  // docs/model.md (sim.dt): noise-free asymmetric crossings are deterministic and insensitive to dt.
  Scenario coarse = testing::shipped("blocking.toml", {"model.noise_std=0"});
  Scenario fine = coarse;
  fine.sim.dt = 0.001;
  const Summary a = run_summary(coarse), b = run_summary(fine);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(a.aircraft[i].flight_time && b.aircraft[i].flight_time);
    EXPECT_NEAR(*a.aircraft[i].flight_time, *b.aircraft[i].flight_time, 0.1);
  }
}

}  // namespace
}  // namespace sidestep
