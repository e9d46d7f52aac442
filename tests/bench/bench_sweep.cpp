// The paper's 200-encounter sweep (400 simulations): the issue asks for < 2 s on 2 cores.
#include <benchmark/benchmark.h>

#include "core/sweep.h"
#include "core/sweep_spec.h"

namespace {

void BM_PaperSweep(benchmark::State& state) {
  const sidestep::SweepSpecLoad load =
      sidestep::load_sweep_spec(std::string(SIDESTEP_SCENARIOS) + "/sweep-paper.toml");
  if (!load.ok()) {
    state.SkipWithError(load.error.c_str());
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto records = sidestep::run_sweep(load.spec, 0, load.spec.runs, threads);
    benchmark::DoNotOptimize(records.data());
  }
  state.counters["simulations"] = static_cast<double>(2 * load.spec.runs);
}
BENCHMARK(BM_PaperSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
