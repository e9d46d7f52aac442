// Golden hashes (Box2D's test_determinism): the state after N steps, and every step's
// outputs (commands, modes, pair arcs, closest pair, infeasible count), pinned as
// constants for the shipped encounters and two crowds, at 1, 2 and 3 threads, with
// opinions and with the filter alone. A change of the step that is meant to keep the
// results (a refactor, a faster path) must keep these constants. If a change is meant
// to change results, say so in its commit and update the constants with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/generators.h"
#include "core/hash.h"
#include "core/run.h"
#include "core/simulation.h"
#include "field_of.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

struct Hashes {
  std::uint64_t state = 0;    // state_hash after the steps
  std::uint64_t outputs = 0;  // FNV-1a over every step's outputs, in step order
};

void add_outputs(const StepOutput& w, Fnv1a& f) {
  const Commands& c = w.commands;
  for (const auto* v : {&c.desired, &c.nominal, &c.safe, &c.opinion, &c.attention}) f.array(*v);
  f.array(c.mode), f.array(c.infeasible);
  // The per-pair quantities field by field, each as one array (the bytes the hashes were
  // made from when each quantity had its own array).
  const std::vector<PairCommand>& p = w.pair.command;
  f.array(field_of(p, [](const PairCommand& c) { return c.arc[0]; }));
  f.array(field_of(p, [](const PairCommand& c) { return c.arc[1]; }));
  f.array(field_of(p, [](const PairCommand& c) { return c.attention[0]; }));
  f.array(field_of(p, [](const PairCommand& c) { return c.attention[1]; }));
  f.array(field_of(p, [](const PairCommand& c) { return c.bearing_rate; }));
  f.array(field_of(p, [](const PairCommand& c) { return c.distance; }));
  f.value(w.min_distance), f.value(w.infeasible_count);
}

// Steps until `steps` steps are done or everyone has arrived.
Hashes hashes(const Scenario& s, std::int64_t steps, int threads) {
  State st = initial_state(s);
  StepWork work(threads);
  Fnv1a f;
  for (std::int64_t k = 0; k < steps && !all_arrived(st); ++k) {
    step(s, st, work);
    add_outputs(work.output, f);
  }
  return {state_hash(st), f.h};
}

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64 "ULL", v);
  return buf;
}

// Scenario under test and its pinned hashes, with opinions and with the filter alone.
struct Case {
  std::string name;
  Scenario scenario;
  std::int64_t steps;  // at most; a whole run stops at max_steps or when all arrived
  Hashes opinion, filter;
  // The constants of the first cases were pinned with the paper's heading estimate
  // (E11), before the rotation estimate became the default; the last test pins it.
  Estimate estimate = Estimate::heading;
  Coupling coupling = Coupling::pair;
  // And before the keep-right rule (opinion.crowd_detour) joined the defaults, and
  // the crowd's self-weight (opinion.crowd_self_weight; 1 is the paper's a).
  double crowd_detour = 0.0;  // rad
  double crowd_self_weight = 1.0;
};

void expect_pinned(const Case& c) {
  for (const bool enabled : {true, false}) {
    Scenario s = c.scenario;
    s.opinion.enabled = enabled;
    s.opinion.estimate = c.estimate, s.opinion.coupling = c.coupling;
    s.opinion.crowd_detour = c.crowd_detour;
    s.opinion.crowd_self_weight = c.crowd_self_weight;
    const Hashes want = enabled ? c.opinion : c.filter;
    for (int threads : {1, 2, 3}) {
      const Hashes got = hashes(s, std::min(c.steps, max_steps(s)), threads);
      const std::string what = c.name + (enabled ? ", opinions" : ", filter only") + ", " +
                               std::to_string(threads) + " thread(s)";
      EXPECT_EQ(got.state, want.state) << what << ": state " << hex(got.state);
      EXPECT_EQ(got.outputs, want.outputs) << what << ": outputs " << hex(got.outputs);
    }
  }
}

constexpr std::int64_t kWholeRun = INT64_MAX;

// Filter-only pins, shared by every test of the scenario: the estimate, the coupling
// and the detour act only with opinions on.
constexpr Hashes kEightFilterOnly{0xf4a1a73fb1014eecULL, 0x09be145760a0895aULL};
constexpr Hashes kCrowd2000FilterOnly{0x20a55d695813202cULL, 0xe31a2272e5d36ae7ULL};
constexpr Hashes kRingFilterOnly{0x3d6c45c186e4e280ULL, 0xd2c278ebd1256af7ULL};

// Whole runs of the shipped two-aircraft encounters and of the eight-aircraft swap
// (pairs found within a finite sensing radius, several pairs per aircraft).
TEST(GoldenHashes, ShippedEncounters) {
  expect_pinned({"symmetric.toml", testing::shipped("symmetric.toml"), kWholeRun,
                 {0xb5a4f2751261121dULL, 0xd488c9ae4ad23c70ULL},
                 {0x8fb26768bbdd29fdULL, 0x7f13b75ab9fc23f4ULL}});
  expect_pinned({"blocking.toml", testing::shipped("blocking.toml"), kWholeRun,
                 {0xed6c5375afa0ce77ULL, 0x03f1b2e04f435214ULL},
                 {0xb96e9388b17f658eULL, 0xbce98d35b4198207ULL}});
  expect_pinned({"eight.toml", testing::shipped("eight.toml"), kWholeRun,
                 {0x6f46b2495f975960ULL, 0x91c01e748d511881ULL},
                 kEightFilterOnly});
}

// Dense random crowds through the broad phase: 2,000 aircraft (every loop on one
// chunk) and 7,000 (the loops split into chunks at 2 and 3 threads).
TEST(GoldenHashes, RandomCrowds) {
  expect_pinned({"benchmark_crowd(2000)", benchmark_crowd(2000), 300,
                 {0xdf911c6aa7cfbb62ULL, 0xaeccf9e91700bd23ULL},
                 kCrowd2000FilterOnly});
  expect_pinned({"benchmark_crowd(7000, 3)", benchmark_crowd(7000, 3), 100,
                 {0x24270f9c3f6ba498ULL, 0x43b45ee44c902b7fULL},
                 {0x8423e1050bc51d5cULL, 0x3c0b2d3212ee7552ULL}});
}

// 16 aircraft on a circle of radius 8 m swapping sides, with the crowd's sensing radius.
Scenario ring_of_16() {
  Scenario ring = default_scenario();
  ring.name = "ring of 16";
  ring.aircraft = ring_crowd(16, 8.0, {0.0, 0.0}, "R");
  ring.model.sensing_radius = default_sensing_radius(ring);
  return ring;
}

// A ring converging on its centre: many arcs per aircraft, infeasible aircraft and
// the least-violating heading; once through the broad phase and once all-pairs.
TEST(GoldenHashes, RingCrowd) {
  Scenario ring = ring_of_16();
  expect_pinned({"ring of 16, sensing radius", ring, 1200,
                 {0xe45329cfe93c20b6ULL, 0xbecfeda825f0ab49ULL},
                 kRingFilterOnly});
  ring.model.sensing_radius = kInf;
  expect_pinned({"ring of 16, all pairs", ring, 1200,
                 {0x34d5e2f11fffda82ULL, 0xb7a0dbfb866435a6ULL},
                 {0x167db751dd615f98ULL, 0x193c73acb8faeaf1ULL}});
}

// The rotation estimate (docs/model.md, "The estimate") and network coupling,
// on the eight-aircraft swap and the ring (the filter-only hashes do not depend on them).
TEST(GoldenHashes, RotationEstimateAndNetworkCoupling) {
  Scenario ring = ring_of_16();
  expect_pinned({"eight.toml, rotation", testing::shipped("eight.toml"), kWholeRun,
                 {0xe1f437f7ebe0fb47ULL, 0xe856e31791c8653cULL}, kEightFilterOnly, Estimate::rotation, Coupling::pair});
  expect_pinned({"eight.toml, rotation, network", testing::shipped("eight.toml"), kWholeRun,
                 {0xce09cc9e5818aa2fULL, 0xe856e31791c8653cULL}, kEightFilterOnly, Estimate::rotation, Coupling::network});
  expect_pinned({"ring of 16, rotation", ring, 1200, {0xf891f3984506dca9ULL, 0x019ebc3630da7d0dULL},
                 kRingFilterOnly, Estimate::rotation, Coupling::pair});
  expect_pinned({"ring of 16, rotation, network", ring, 1200, {0x25bdf1566b7f73b6ULL, 0x8e7ba73f61a8f4f0ULL},
                 kRingFilterOnly, Estimate::rotation, Coupling::network});
}

// Today's defaults in crowds: the blend estimate, the keep-right rule and the crowd's
// self-weight (docs/model.md, "Many aircraft"; re-pinned 2026-12-23 when the detour's
// default went from 0.8 to 0.9 rad, measured there). Encounters one at a time (the shipped ones above)
// never have two unsafe arcs, so the rule leaves their hashes alone.
TEST(GoldenHashes, DefaultsInCrowds) {
  const OpinionParams op = default_scenario().opinion;
  expect_pinned({"ring of 16, defaults", ring_of_16(), 1200,
                 {0xcf622aadc3cb8868ULL, 0x780ad12c155a54cdULL}, kRingFilterOnly,
                 op.estimate, op.coupling, op.crowd_detour, op.crowd_self_weight});
  expect_pinned({"benchmark_crowd(2000), defaults", benchmark_crowd(2000), 300,
                 {0xb1651595f85af2c9ULL, 0xd6f60c3cdc7b9227ULL}, kCrowd2000FilterOnly,
                 op.estimate, op.coupling, op.crowd_detour, op.crowd_self_weight});
}

// opinion.communication in a crowd: each side reads the other's opinion before the step,
// from the pair's state of the last step or 0 for a pair new this step, while pairs
// appear and vanish (pinned 2026-12-24 on main at 184b568, before the pairs' states
// stopped being merged into a new list ahead of stage 3, and kept by that change). With
// communication and no bias a pair's opinions never leave 0, so the aircraft get biases.
TEST(GoldenHashes, CommunicationInCrowds) {
  Scenario crowd = benchmark_crowd(2000);
  for (std::size_t k = 0; k < crowd.aircraft.size(); ++k)
    crowd.aircraft[k].bias = 0.3 * static_cast<double>(static_cast<int>(k % 3) - 1);  // -0.3, 0, 0.3
  const OpinionParams op = default_scenario().opinion;
  crowd.opinion.communication = true;
  expect_pinned({"benchmark_crowd(2000), defaults, communication", crowd, 300,
                 {0x5e7dfdeb4db2b194ULL, 0x8d1dc761a7c2e333ULL}, kCrowd2000FilterOnly,
                 op.estimate, op.coupling, op.crowd_detour, op.crowd_self_weight});
  expect_pinned({"benchmark_crowd(2000), rotation, network, communication", crowd, 300,
                 {0x0c1fe9399f86339bULL, 0xf016e8bce116023eULL}, kCrowd2000FilterOnly,
                 Estimate::rotation, Coupling::network});
}

}  // namespace
}  // namespace sidestep
