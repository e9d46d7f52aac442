// The order the aircraft are stepped in (core/aircraft_order.h): stepping them in any
// order gives the bits of stepping them in the file's order, once the state and the
// outputs are put back in the file's order; SteppedRun steps large scenarios in the
// spatial order and reports in the file's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>

#include "core/aircraft_order.h"
#include "core/generators.h"
#include "core/hash.h"
#include "core/rng.h"
#include "core/run.h"
#include "core/simulation.h"
#include "field_of.h"

namespace sidestep {
namespace {

// A crowd that meets: a ring converging on its centre inside a dense random crowd, with
// mixed speeds, an aircraft flying the filter alone, and noise; and a file of aircraft
// in formation, whose pairs have a relative velocity and a y offset of exactly 0 (the
// sign of zero must come out as in file order).
Scenario meeting_crowd() {
  Scenario s = default_scenario();
  s.aircraft = ring_crowd(24, 9.0, {0.0, 0.0}, "R");
  const std::vector<AircraftDef> dense =
      random_crowd(260, {-60.0, -60.0}, {60.0, 60.0}, 3.0, 7, "D");
  s.aircraft.insert(s.aircraft.end(), dense.begin(), dense.end());
  const double place[] = {0.0, 5.0, 2.5, 10.0, 7.5, 12.5};  // m: some pairs ahead, some behind
  for (int f = 0; f < 6; ++f) {
    AircraftDef a;
    a.name = "F";
    a.name += std::to_string(f + 1);
    a.start = {-70.0 + place[f], 70.0}, a.target = {200.0 + place[f], 70.0};
    a.opinion = f != 2;
    s.aircraft.push_back(a);
  }
  for (std::size_t i = 0; i + 6 < s.aircraft.size(); i += 5) s.aircraft[i].speed = 1.3;
  s.aircraft[3].opinion = false;
  s.model.sensing_radius = default_sensing_radius(s);
  s.sim.dt = 0.05;               // s: the ring meets at its centre after 180 steps
  s.model.goal_tolerance = 2.0;  // m: some arrive within the steps below
  return s;
}

// A fixed random permutation of 0..n-1 (Fisher-Yates on splitmix64).
std::vector<int> shuffled_indices(std::size_t n, std::uint64_t seed) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  for (std::size_t k = n; k > 1; --k) std::swap(v[k - 1], v[splitmix64(seed + k) % k]);
  return v;
}

// Bit for bit (== would take -0 for +0): the index of the first difference, or -1.
template <class T>
long first_difference(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(&a[k], &b[k], sizeof(T)) != 0) return static_cast<long>(k);
  return -1;
}

// s with the file's aircraft shuffle[0], shuffle[1], ... listed first, second, ...
Scenario listed_as(const Scenario& s, const std::vector<int>& shuffle) {
  Scenario out = s;
  for (std::size_t i = 0; i < shuffle.size(); ++i)
    out.aircraft[i] = s.aircraft[static_cast<std::size_t>(shuffle[i])];
  return out;
}

void expect_same_output(const StepOutput& a, const StepOutput& b, int at) {
  const Commands &ca = a.commands, &cb = b.commands;
  const PairCommands &pa = a.pair, &pb = b.pair;
  auto distance = [](const PairCommand& p) { return p.distance; };
  auto rate = [](const PairCommand& p) { return p.bearing_rate; };
  auto attention_i = [](const PairCommand& p) { return p.attention[0]; };
  auto attention_j = [](const PairCommand& p) { return p.attention[1]; };
  auto bearing_i = [](const PairCommand& p) { return p.arc[0].bearing; };
  auto bearing_j = [](const PairCommand& p) { return p.arc[1].bearing; };
  auto half_width_i = [](const PairCommand& p) { return p.arc[0].half_width; };
  auto half_width_j = [](const PairCommand& p) { return p.arc[1].half_width; };
  const std::pair<const char*, long> checks[] = {
      {"safe", first_difference(ca.safe, cb.safe)},
      {"nominal", first_difference(ca.nominal, cb.nominal)},
      {"desired", first_difference(ca.desired, cb.desired)},
      {"opinion", first_difference(ca.opinion, cb.opinion)},
      {"attention", first_difference(ca.attention, cb.attention)},
      {"mode", first_difference(ca.mode, cb.mode)},
      {"infeasible", first_difference(ca.infeasible, cb.infeasible)},
      {"pair aircraft", first_difference(pa.aircraft, pb.aircraft)},
      {"distance", first_difference(field_of(pa.command, distance), field_of(pb.command, distance))},
      {"bearing rate", first_difference(field_of(pa.command, rate), field_of(pb.command, rate))},
      {"attention_i", first_difference(field_of(pa.command, attention_i), field_of(pb.command, attention_i))},
      {"attention_j", first_difference(field_of(pa.command, attention_j), field_of(pb.command, attention_j))},
      {"arc_i bearing", first_difference(field_of(pa.command, bearing_i), field_of(pb.command, bearing_i))},
      {"arc_j bearing", first_difference(field_of(pa.command, bearing_j), field_of(pb.command, bearing_j))},
      {"arc_i half-width",
       first_difference(field_of(pa.command, half_width_i), field_of(pb.command, half_width_i))},
      {"arc_j half-width",
       first_difference(field_of(pa.command, half_width_j), field_of(pb.command, half_width_j))},
  };
  for (const auto& [name, at_index] : checks) ASSERT_EQ(at_index, -1) << name << ", step " << at;
  ASSERT_EQ(std::memcmp(&a.min_distance, &b.min_distance, sizeof(double)), 0) << "step " << at;
  ASSERT_EQ(a.infeasible_count, b.infeasible_count) << "step " << at;
}

// Steps s in file order and in `order`, comparing state and outputs at every step.
void expect_order_changes_no_bit(const Scenario& s, const AircraftOrder& order, int threads,
                                 int steps) {
  State file_st = initial_state(s);
  StepWork file_work(1);
  const Scenario stepped = in_stepped_order(s, order);
  State st = initial_state(stepped);
  StepWork work(threads, order.file);
  StepOutput translated;
  int pairs_seen = 0, turned_seen = 0;
  for (int k = 0; k < steps; ++k) {
    step(s, file_st, file_work);
    step(stepped, st, work);
    in_file_order(work.output, order, translated);
    expect_same_output(file_work.output, translated, k);
    if (::testing::Test::HasFatalFailure()) return;
    ASSERT_EQ(state_hash(in_file_order(st, order)), state_hash(file_st)) << "step " << k;
    pairs_seen += static_cast<int>(st.pairs.size());
    for (const PairState& p : st.pairs)
      turned_seen +=
          order.file[static_cast<std::size_t>(p.i)] > order.file[static_cast<std::size_t>(p.j)];
  }
  EXPECT_GT(pairs_seen, 10 * steps);       // the crowd does meet
  EXPECT_GT(turned_seen, pairs_seen / 4);  // and the order turns many pairs round
  EXPECT_GT(std::count(file_st.arrived.begin(), file_st.arrived.end(), 1), 0);
}

TEST(AircraftOrder, AnyOrderGivesTheFileOrdersBitsWithPairCoupling) {
  const Scenario s = meeting_crowd();
  expect_order_changes_no_bit(s, order_from(shuffled_indices(s.aircraft.size(), 11)), 1, 260);
}

TEST(AircraftOrder, AnyOrderGivesTheFileOrdersBitsWithNetworkCouplingOnTwoThreads) {
  Scenario s = meeting_crowd();
  s.opinion.coupling = Coupling::network;
  expect_order_changes_no_bit(s, order_from(shuffled_indices(s.aircraft.size(), 12)), 2, 260);
}

TEST(AircraftOrder, AnyOrderGivesTheFileOrdersBitsForEveryEstimate) {
  for (Estimate e : {Estimate::heading, Estimate::rotation, Estimate::blend}) {
    Scenario s = meeting_crowd();
    s.opinion.estimate = e;
    s.opinion.communication = e == Estimate::heading;
    SCOPED_TRACE(static_cast<int>(e));
    expect_order_changes_no_bit(s, order_from(shuffled_indices(s.aircraft.size(), 13)), 1, 160);
  }
}

TEST(AircraftOrder, SpatialOrderForLargeScenariosDoesNotDependOnTheFilesOrder) {
  EXPECT_TRUE(spatial_order(meeting_crowd()).identity());  // fewer than kSpatialOrderFrom
  const Scenario s = benchmark_crowd(5000, 2);
  const std::vector<int> shuffle = shuffled_indices(s.aircraft.size(), 14);
  Scenario listed = listed_as(s, shuffle);
  const AircraftOrder a = spatial_order(s), b = spatial_order(listed);
  EXPECT_TRUE(a.identity());  // the generator numbers along a Z-order of its own box
  ASSERT_FALSE(b.identity());
  ASSERT_EQ(b.file.size(), s.aircraft.size());
  for (std::size_t u = 0; u < b.stepped.size(); ++u)  // a permutation and its inverse
    ASSERT_EQ(b.file[static_cast<std::size_t>(b.stepped[u])], static_cast<int>(u));
  EXPECT_TRUE(spatial_order(in_stepped_order(listed, b)).identity());  // in order already
  // The order depends on the starts, not on how the file lists them.
  const AircraftOrder c = spatial_order(in_random_order(listed, 99));
  ASSERT_FALSE(c.identity());
  const Scenario relisted = in_random_order(listed, 99);
  for (std::size_t i = 0; i < b.file.size(); ++i)
    ASSERT_EQ(relisted.aircraft[static_cast<std::size_t>(c.file[i])].name,
              listed.aircraft[static_cast<std::size_t>(b.file[i])].name)
        << i;
}

TEST(AircraftOrder, SteppedRunReportsInTheFileOrderWithItsBits) {
  Scenario s = benchmark_crowd(6000, 3);
  const std::vector<int> shuffle = shuffled_indices(s.aircraft.size(), 15);
  Scenario listed = listed_as(s, shuffle);
  listed.model.goal_tolerance = 2.0;  // some arrive
  listed.model.radius = 4.0;          // and some lose separation: lost pairs to translate
  listed.sim.duration = 30 * listed.sim.dt;
  ASSERT_FALSE(spatial_order(listed).identity());
  // The file's order, stepped by hand.
  State st = initial_state(listed);
  StepWork work(1);
  Summary expected = start_summary(listed);
  std::uint64_t observed_hash = 0, expected_hash = 0;
  for (std::int64_t k = 0; k < max_steps(listed); ++k) {
    expected_hash = state_hash(st) ^ (expected_hash * 1099511628211ULL);
    step(listed, st, work);
    accumulate(listed, work.output, expected);
  }
  finish_summary(st, expected);
  const RunResult r = run(
      listed,
      [&](const State& before, const StepOutput&) {
        observed_hash = state_hash(before) ^ (observed_hash * 1099511628211ULL);
      },
      2);
  EXPECT_EQ(observed_hash, expected_hash);  // observers see the file's order
  EXPECT_EQ(state_hash(r.final_state), state_hash(st));
  ASSERT_EQ(r.summary.aircraft.size(), expected.aircraft.size());
  for (std::size_t u = 0; u < expected.aircraft.size(); ++u) {
    const AircraftSummary &a = r.summary.aircraft[u], &b = expected.aircraft[u];
    ASSERT_EQ(a.id, b.id);
    ASSERT_EQ(a.name, b.name);
    ASSERT_EQ(a.arrived, b.arrived) << u;
    ASSERT_EQ(a.flight_time, b.flight_time) << u;
    ASSERT_EQ(a.path_length, b.path_length) << u;
    ASSERT_EQ(a.time_avoiding, b.time_avoiding) << u;
    ASSERT_EQ(a.final_opinion, b.final_opinion) << u;
    ASSERT_EQ(a.longest_blocking, b.longest_blocking) << u;
    ASSERT_EQ(a.longest_blocking_start, b.longest_blocking_start) << u;
  }
  // The longest spell is named by the file's index, whatever order the run stepped in.
  EXPECT_GE(longest_spell_aircraft(expected), 0);
  EXPECT_EQ(longest_spell_aircraft(r.summary), longest_spell_aircraft(expected));
  EXPECT_FALSE(expected.lost_pairs.empty());
  EXPECT_EQ(r.summary.lost_pairs, expected.lost_pairs);
  EXPECT_EQ(r.summary.min_separation, expected.min_separation);
  EXPECT_EQ(r.summary.infeasible_steps, expected.infeasible_steps);
}

}  // namespace
}  // namespace sidestep
