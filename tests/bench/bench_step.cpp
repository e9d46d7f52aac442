// The cost of one two-aircraft step and of a whole symmetric encounter.
#include <benchmark/benchmark.h>

#include "core/run.h"
#include "core/scenario_io.h"
#include "core/simulation.h"

namespace {

sidestep::Scenario symmetric() {
  const auto load = sidestep::load_scenario_file(SIDESTEP_SCENARIOS "/symmetric.toml");
  if (!load.ok()) throw std::runtime_error(load.error);
  return load.scenario;
}

// One step of the symmetric crossing in its blocking phase (t = 10 s).
void BM_TwoAircraftStep(benchmark::State& bench) {
  sidestep::Scenario s = symmetric();
  s.opinion.enabled = bench.range(0) != 0;
  sidestep::State st = sidestep::initial_state(s);
  sidestep::StepWork work;
  for (int k = 0; k < 1000; ++k) sidestep::step(s, st, work);
  const sidestep::State start = st;
  int n = 0;
  for (auto _ : bench) {
    sidestep::step(s, st, work);
    if (++n == 1000) st = start, n = 0;  // stay inside the encounter
    benchmark::DoNotOptimize(st.x.data());
  }
  bench.SetItemsProcessed(bench.iterations() * 2);  // aircraft-steps
  bench.counters["ns_per_aircraft_step"] = benchmark::Counter(
      static_cast<double>(bench.iterations()) * 2.0,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TwoAircraftStep)->Arg(0)->Arg(1)->ArgName("opinion");

// A whole symmetric encounter, about 3,000 steps, with the summary.
void BM_SymmetricEncounter(benchmark::State& bench) {
  sidestep::Scenario s = symmetric();
  s.opinion.enabled = bench.range(0) != 0;
  double aircraft_steps = 0.0;
  for (auto _ : bench) {
    const sidestep::RunResult r = sidestep::run(s);
    benchmark::DoNotOptimize(r.summary.time);
    aircraft_steps += 2.0 * static_cast<double>(r.final_state.step);
  }
  // Averaged over the whole encounter (cruise, avoidance, summary): the same counter as
  // the single step's, which CSV output needs in every row anyway.
  bench.counters["ns_per_aircraft_step"] =
      benchmark::Counter(aircraft_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SymmetricEncounter)->Arg(0)->Arg(1)->ArgName("opinion")->Unit(benchmark::kMicrosecond);

}  // namespace
