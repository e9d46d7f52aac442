// The step on dense random crowds (core/generators.h benchmark_crowd: one aircraft per
// 100 m^2) from 100 to 1,000,000 aircraft, on one and two threads, and inside the
// conflicts of the crowd set (ring-1000 at its centre, the dense airspace) on one.
// Run: tests/bench/run_crowd_bench (writes tests/bench/results/).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "core/aircraft_order.h"
#include "core/generators.h"
#include "core/scenario_io.h"
#include "core/simulation.h"

namespace {

// Arguments: aircraft, threads, and 1 to list them in random order.
void BM_CrowdStep(benchmark::State& bench) {
  const int count = static_cast<int>(bench.range(0));
  const int threads = static_cast<int>(bench.range(1));
  const sidestep::Scenario spatial = sidestep::benchmark_crowd(count);
  const sidestep::Scenario listed =
      bench.range(2) != 0 ? sidestep::in_random_order(spatial, 0x5eed0000ULL) : spatial;
  // Stepped as SteppedRun steps it: in the spatial order of the starts, the aircraft's
  // constants copied once.
  const sidestep::AircraftOrder order = sidestep::spatial_order(listed);
  const sidestep::Scenario s = sidestep::in_stepped_order(listed, order);
  sidestep::State st = sidestep::initial_state(s);
  sidestep::StepWork work(threads, order.file);
  sidestep::fix_aircraft(s, work);
  for (int k = 0; k < 5; ++k) sidestep::step(s, st, work);  // build the tree, size the scratch
  std::int64_t rebuilds = 0;
  for (auto _ : bench) {
    sidestep::step(s, st, work);
    rebuilds += work.output.rebuilt ? 1 : 0;
    benchmark::DoNotOptimize(st.x.data());
  }
  const double aircraft_steps = static_cast<double>(bench.iterations()) * count;
  bench.SetItemsProcessed(static_cast<std::int64_t>(aircraft_steps));
  bench.counters["ns_per_aircraft_step"] =
      benchmark::Counter(aircraft_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bench.counters["pairs_per_aircraft"] = static_cast<double>(st.pairs.size()) / count;
  bench.counters["threads"] = threads;
  bench.counters["rebuilds"] = static_cast<double>(rebuilds);  // of the broad phase, timed
}
// A fixed number of steps per size, the same on one and two threads: the crowd's pairs grow
// as it flies (100k: 0.51 per aircraft at step 200, 0.55 at step 600), so a count chosen by
// time would time later, dearer steps on two threads and understate their speed-up.
// 2 million aircraft-steps, at least 480 steps (as `sidestep bench`): the broad phase
// rebuilds about every 240 steps, so that the steps timed hold two rebuilds, as many as
// their share (the counter `rebuilds` says how many).
std::int64_t crowd_steps(int aircraft) { return std::max<std::int64_t>(480, 2'000'000 / aircraft); }

void register_crowd_steps(int aircraft, int random_order) {
  benchmark::RegisterBenchmark("BM_CrowdStep", BM_CrowdStep)
      ->Args({aircraft, 1, random_order})
      ->Args({aircraft, 2, random_order})
      ->ArgNames({"aircraft", "threads", "random_order"})
      ->Iterations(crowd_steps(aircraft))
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

const bool crowd_steps_registered = [] {
  for (int aircraft : {100, 1000, 10000, 100000, 1000000}) register_crowd_steps(aircraft, 0);
  register_crowd_steps(100000, 1);
  return true;
}();

}  // namespace

namespace {

// The step inside a conflict: a case of the crowd set (docs/crowds.md) flown to the
// moment it is densest, then timed for a fixed number of steps (the conflict lasts
// far longer than that). Arguments: the case and the time it is advanced to (s). Cases 2
// and 3 are the same with the filter alone, where most aircraft at the centre have their
// circle covered and take the least-violating heading.
struct ConflictCase {
  const char* file;
  double dense_at;  // s
  bool opinions = true;
};
constexpr ConflictCase kConflicts[] = {
    {"crowds/ring-1000.toml", 290.0},  // radius 300 m at 1 m/s: the centre at ~300 s
    {"crowds/dense-high.toml", 30.0},  // 400 in 120 m, most infeasible steps early
    {"crowds/ring-1000.toml", 290.0, false},
    {"crowds/dense-high.toml", 30.0, false},
};

void BM_ConflictStep(benchmark::State& bench) {
  const ConflictCase& c = kConflicts[bench.range(0)];
  const sidestep::ScenarioLoad load =
      sidestep::load_scenario_file(std::string(SIDESTEP_SCENARIOS) + "/" + c.file);
  if (!load.ok()) {
    bench.SkipWithError(load.error.c_str());
    return;
  }
  sidestep::Scenario s = load.scenario;
  s.opinion.enabled = c.opinions;
  sidestep::State st = sidestep::initial_state(s);
  sidestep::StepWork work(1);
  sidestep::fix_aircraft(s, work);  // as SteppedRun steps it
  while (st.time < c.dense_at) sidestep::step(s, st, work);
  std::int64_t infeasible = 0, rebuilds = 0;
  for (auto _ : bench) {
    sidestep::step(s, st, work);
    infeasible += work.output.infeasible_count;
    rebuilds += work.output.rebuilt ? 1 : 0;
    benchmark::DoNotOptimize(st.x.data());
  }
  const double n = static_cast<double>(s.aircraft.size());
  const double aircraft_steps = static_cast<double>(bench.iterations()) * n;
  bench.SetLabel(std::string(c.file) + (c.opinions ? "" : ", filter alone"));
  bench.counters["ns_per_aircraft_step"] =
      benchmark::Counter(aircraft_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bench.counters["pairs_per_aircraft"] = static_cast<double>(st.pairs.size()) / n;
  bench.counters["infeasible_share"] = static_cast<double>(infeasible) / aircraft_steps;
  bench.counters["rebuilds"] = static_cast<double>(rebuilds);  // of the broad phase, timed
}
BENCHMARK(BM_ConflictStep)
    ->DenseRange(0, 3)
    ->ArgName("case")
    ->Iterations(500)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
