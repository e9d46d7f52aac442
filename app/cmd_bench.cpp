// sidestep bench: the step's speed on a dense random crowd (or a scenario file).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <utility>

#include "commands.h"
#include "core/aircraft_order.h"
#include "core/generators.h"
#include "core/scenario_io.h"
#include "core/simulation.h"
#include "options.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep bench [--aircraft N] [--steps S] [--threads T] [--shuffle]
                      [SCENARIO]

Time S steps (after one warm-up step) of N aircraft in a dense random crowd (one
aircraft per 100 m^2, starts and targets 3 m apart, the default sensing radius),
or of the given scenario file, and print:
  RATE aircraft-steps/s, ns per aircraft-step, the broad phase's rebuilds among
  the timed steps, and peak memory (getrusage).

options:
  --aircraft N   crowd size (default 10000; ignored with a SCENARIO)
  --steps S      steps to time (default 480: the crowd rebuilds its broad phase
                 about every 240 steps, and a run that times none of them
                 understates the cost; docs/scaling.md, "Verlet skin")
  --threads T    threads to step on (default 1)
  --seed N       crowd layout seed (default 1)
  --shuffle      list the aircraft in a fixed random order first, as a file may;
                 like run, bench steps 4096 or more aircraft in the spatial order of
                 their starts (docs/scaling.md, "Files in random order")
  --help         this text

exit codes: 0 success, 2 bad usage or input.
)";

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

}  // namespace

int bench_command(const Args& args) {
  try {
    const Options opt(args, {"--help", "--shuffle"},
                      {"--aircraft", "--steps", "--threads", "--seed"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() > 1)
      throw UsageError{"expected at most one scenario file (sidestep bench --help)"};
    const long long count = opt.integer("--aircraft", 2).value_or(10000);
    const long long steps = opt.integer("--steps", 1).value_or(480);
    const long long threads = opt.integer("--threads", 1).value_or(1);
    const long long seed = opt.integer("--seed", 0).value_or(1);
    if (count > 10'000'000) throw UsageError{"--aircraft: at most 10000000"};
    if (threads > 256) throw UsageError{"--threads: at most 256"};

    const double base_mb = peak_rss_mb();
    Scenario s;
    if (opt.positionals().empty()) {
      s = benchmark_crowd(static_cast<int>(count), static_cast<std::uint64_t>(seed));
    } else {
      const ScenarioLoad load = load_scenario_file(opt.positionals()[0]);
      if (!load.ok()) {
        std::fprintf(stderr, "sidestep bench: %s\n", load.error.c_str());
        return 2;
      }
      s = load.scenario;
    }
    if (opt.has("--shuffle")) s = in_random_order(std::move(s), 0x5eed0000ULL);
    const AircraftOrder order = spatial_order(s);  // as SteppedRun steps it
    if (!order.identity()) s = in_stepped_order(s, order);
    State st = initial_state(s);
    StepWork work(static_cast<int>(threads), order.file);
    fix_aircraft(s, work);
    step(s, st, work);  // warm-up: builds the broad phase and sizes the scratch
    long long rebuilds = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long long k = 0; k < steps; ++k) {
      step(s, st, work);
      rebuilds += work.output.rebuilt ? 1 : 0;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const double n = static_cast<double>(st.x.size());
    const double aircraft_steps = n * static_cast<double>(steps);
    const double peak = peak_rss_mb();
    std::printf("sidestep bench: %s, %.0f aircraft, %lld steps, %lld thread%s\n", s.name.c_str(),
                n, steps, threads, threads == 1 ? "" : "s");
    if (!order.identity()) std::printf("stepped in the spatial order of the starts\n");
    std::printf("%.0f aircraft-steps/s\n", aircraft_steps / seconds);
    std::printf("%.1f ns per aircraft-step\n", 1e9 * seconds / aircraft_steps);
    std::printf("%zu pairs at the end (%.2f per aircraft), %d infeasible\n", st.pairs.size(),
                static_cast<double>(st.pairs.size()) / n, work.output.infeasible_count);
    std::printf("%lld broad-phase rebuilds in the timed steps\n", rebuilds);
    std::printf("peak memory %.1f MB (getrusage), %.0f bytes per aircraft above the %.1f MB "
                "at start\n", peak, (peak - base_mb) * 1024.0 * 1024.0 / n, base_mb);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep bench: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
