// The step on dense random crowds (core/generators.h benchmark_crowd: one aircraft per
// 100 m^2) from 100 to 100,000 aircraft, on one and two threads.
// Run: tests/bench/run_crowd_bench (writes tests/bench/results/).
#include <benchmark/benchmark.h>

#include "core/generators.h"
#include "core/simulation.h"

namespace {

void BM_CrowdStep(benchmark::State& bench) {
  const int count = static_cast<int>(bench.range(0));
  const int threads = static_cast<int>(bench.range(1));
  const sidestep::Scenario s = sidestep::benchmark_crowd(count);
  sidestep::State st = sidestep::initial_state(s);
  sidestep::StepWork work(threads);
  for (int k = 0; k < 5; ++k) sidestep::step(s, st, work);  // build the tree, size the scratch
  for (auto _ : bench) {
    sidestep::step(s, st, work);
    benchmark::DoNotOptimize(st.x.data());
  }
  const double aircraft_steps = static_cast<double>(bench.iterations()) * count;
  bench.SetItemsProcessed(static_cast<std::int64_t>(aircraft_steps));
  bench.counters["ns_per_aircraft_step"] =
      benchmark::Counter(aircraft_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bench.counters["pairs_per_aircraft"] = static_cast<double>(st.pairs.size()) / count;
  bench.counters["threads"] = threads;
}
BENCHMARK(BM_CrowdStep)
    ->ArgsProduct({{100, 1000, 10000, 100000}, {1, 2}})
    ->ArgNames({"aircraft", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
