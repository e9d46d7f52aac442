// The Box2D broad phase finds exactly the all-pairs search's pairs, step after step.
#include <gtest/gtest.h>

#include <cmath>

#include "core/broad_phase.h"
#include "core/encounters.h"
#include "core/generators.h"
#include "core/rng.h"
#include "core/simulation.h"

namespace sidestep {
namespace {

// A crowd moved by random walks (big jumps now and then) with some arrivals.
void expect_same_pairs_as_all_pairs(int count, double radius, ThreadPool* pool, std::uint64_t seed) {
  Scenario s = benchmark_crowd(count, seed);
  s.model.sensing_radius = radius;
  State st = initial_state(s);
  BroadPhase bp;
  std::vector<AircraftPair> fast, slow;
  const std::uint64_t key = stream_key(seed, 99);
  std::uint64_t draw = 0;
  for (int k = 0; k < 120; ++k) {
    bp.find_pairs(st, radius, pool, fast);
    find_pairs(s, st, slow);
    ASSERT_EQ(fast, slow) << count << " aircraft, step " << k;
    for (std::size_t i = 0; i < st.x.size(); ++i) {
      const double jump = (k % 40 == 39) ? 3.0 : 0.15;  // m per step
      st.x[i] += jump * (2.0 * unit_uniform(splitmix64(key ^ draw++)) - 1.0);
      st.y[i] += jump * (2.0 * unit_uniform(splitmix64(key ^ draw++)) - 1.0);
      if (unit_uniform(splitmix64(key ^ draw++)) < 0.002) st.arrived[i] = 1;
    }
  }
  EXPECT_GT(slow.size(), 0u);
  EXPECT_GT(bp.rebuilds(), 2);  // the skin ran out: the tree was queried again
}

TEST(BroadPhase, MatchesAllPairsOnRandomCrowds) {
  expect_same_pairs_as_all_pairs(300, 6.35, nullptr, 1);
  expect_same_pairs_as_all_pairs(1000, 12.0, nullptr, 2);
  expect_same_pairs_as_all_pairs(500, 2.0, nullptr, 3);
}

TEST(BroadPhase, MatchesAllPairsOnThreads) {
  ThreadPool pool(3);
  expect_same_pairs_as_all_pairs(2500, 6.35, &pool, 4);  // two chunks
  expect_same_pairs_as_all_pairs(3500, 6.35, &pool, 5);  // three: the tiles' sort merges an odd count
}

// The editor may change the sensing radius between steps: the tiles start again.
TEST(BroadPhase, MatchesAllPairsWhenTheRadiusChanges) {
  Scenario s = benchmark_crowd(2000, 6);
  State st = initial_state(s);
  BroadPhase bp;
  ThreadPool pool(2);
  std::vector<AircraftPair> fast, slow;
  for (int k = 0; k < 12; ++k) {
    s.model.sensing_radius = (k / 3) % 2 == 0 ? 6.35 : 2.5;  // m
    bp.find_pairs(st, s.model.sensing_radius, &pool, fast);
    find_pairs(s, st, slow);
    ASSERT_EQ(fast, slow) << "step " << k;
    for (std::size_t i = 0; i < st.x.size(); ++i) st.x[i] += (i % 2 == 0 ? 1.5 : -1.5);  // m
  }
}

TEST(BroadPhase, PairsAtExactlyTheRadiusCount) {
  Scenario s = default_scenario();
  for (int k = 0; k < 3; ++k) {
    AircraftDef a;
    a.start = {1000.0 + 5.0 * k, -2000.0}, a.target = {0.0, 0.0};
    s.aircraft.push_back(a);
  }
  const State st = initial_state(s);
  BroadPhase bp;
  std::vector<AircraftPair> pairs;
  bp.find_pairs(st, 5.0, nullptr, pairs);
  EXPECT_EQ(pairs, (std::vector<AircraftPair>{{0, 1}, {1, 2}}));
}

// The candidates are the pairs within radius + skin (BroadPhase::kSkinPerRadius) at the last
// rebuild, and the next comes once an aircraft has moved half the skin: two aircraft
// flying head-on at each other from just inside radius + skin close by almost the whole
// skin before it, and must be found as a pair once within the radius. From just outside
// it they never come within it. Checked against the all-pairs search all the way.
TEST(BroadPhase, CandidatesReachTheWholeSkin) {
  const double radius = 4.0, skin = BroadPhase::kSkinPerRadius * radius;  // m
  for (const double start : {radius + 0.99 * skin, radius + 1.01 * skin}) {
    Scenario s = default_scenario();
    s.model.sensing_radius = radius;
    for (int k = 0; k < 2; ++k) {
      AircraftDef a;
      a.start = {k == 0 ? 0.0 : start, 0.0}, a.target = {k == 0 ? 100.0 : -100.0, 0.0};
      s.aircraft.push_back(a);
    }
    State st = initial_state(s);
    BroadPhase bp;
    std::vector<AircraftPair> fast, slow;
    bool met = false;
    for (int k = 0; k <= 1000; ++k) {
      const double moved = 0.4995 * skin * k / 1000.0;  // each, under half the skin
      st.x[0] = moved, st.x[1] = start - moved;
      bp.find_pairs(st, radius, nullptr, fast);
      find_pairs(s, st, slow);
      ASSERT_EQ(fast, slow) << "from " << start << " m, each moved " << moved << " m";
      met = met || !slow.empty();
    }
    EXPECT_EQ(bp.rebuilds(), 1) << "from " << start << " m";  // the first only
    EXPECT_EQ(met, start < radius + skin) << "from " << start << " m";
  }
}

// The step reports its broad phase's rebuilds: the first step builds the candidates, and
// the next rebuild comes once some aircraft has moved half the skin: no sooner than the
// fastest could have (at most speed dt per step), and at most two steps later (most of
// the crowd flies straight). With an infinite sensing radius there is no broad phase to
// rebuild.
TEST(BroadPhase, StepReportsRebuildsAtTheSkinsPace) {
  Scenario s = benchmark_crowd(500, 4);
  const double speed = aircraft_speed(s, 0), dt = s.sim.dt;  // m/s, s: all fly at one speed
  const double half_skin = 0.5 * BroadPhase::kSkinPerRadius * s.model.sensing_radius;  // m
  const long fewest = static_cast<long>(std::floor(half_skin / (speed * dt)));  // steps apart
  State st = initial_state(s);
  StepWork work;
  std::vector<long> rebuilt_at;
  for (long k = 0; k < 3 * fewest; ++k) {
    step(s, st, work);
    if (work.output.rebuilt) rebuilt_at.push_back(k);
  }
  ASSERT_GE(rebuilt_at.size(), 3u);
  EXPECT_EQ(rebuilt_at.front(), 0);
  for (std::size_t r = 1; r < rebuilt_at.size(); ++r) {
    EXPECT_GE(rebuilt_at[r] - rebuilt_at[r - 1], fewest) << "rebuild " << r;
    EXPECT_LE(rebuilt_at[r] - rebuilt_at[r - 1], fewest + 2) << "rebuild " << r;
  }
  s.model.sensing_radius = kInf;
  StepWork all_pairs;
  for (int k = 0; k < 3; ++k) {
    step(s, st, all_pairs);
    EXPECT_FALSE(all_pairs.output.rebuilt);
  }
}

}  // namespace
}  // namespace sidestep
