// sidestep run SCENARIO: simulate headless and report.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "core/run.h"
#include "core/scenario_io.h"
#include "core/summary_json.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"
#include "scenario_options.h"
#include "run_progress.h"
#include "summary_output.h"
#include "trace_csv.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep run SCENARIO [options]

Simulate the scenario file headless until every aircraft arrives or sim.duration
is over, then print a summary.

options:
  --no-opinion             the safety filter alone (the blocking baseline)
  --compare                run the filter alone and with opinions, same seed,
                           and print both with the flight time saved
  --seed N                 override sim.seed
  --threads T              step on T threads (default 1; the result is identical)
  --max-work N             accept up to N aircraft-steps and N/1000 --csv rows
                           (default 1e10; docs/reliability.md)
  --set SECTION.KEY=VALUE  override a value of the file (repeatable), e.g.
                           --set model.noise_std=0, --set aircraft.1.bias=-10
  --csv FILE               one row per aircraft per step:
                           t,id,x,y,heading,desired,nominal,safe,opinion,attention,mode
  --json FILE              the summary as JSON
                           ('-' is standard output for --csv and --json)
  --check                  exit 1 if a pair came closer than the radius or an
                           aircraft did not arrive
  --quiet                  no summary on stdout, no "wrote" lines on stderr
  --help                   this text

Each file written is named on stderr as "sidestep run: wrote FILE ...".

exit codes: 0 success, 1 a --check failed, 2 bad usage or input.
)";

bool check_passed(const Summary& s) {
  if (s.safety_violations > 0) return false;
  for (const AircraftSummary& a : s.aircraft)
    if (!a.arrived) return false;
  return true;
}

}  // namespace

int run_command(const Args& args) {
  try {
    const Options opt(args, {"--no-opinion", "--compare", "--check", "--quiet", "--help"},
                      {"--seed", "--csv", "--json", "--threads", "--max-work"}, {"--set"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1)
      throw UsageError{"expected one scenario file (sidestep run --help)"};
    if (opt.has("--compare") && (opt.has("--no-opinion") || opt.has("--csv")))
      throw UsageError{"--compare runs both modes; it takes neither --no-opinion nor --csv"};

    const int threads = thread_count(opt, 1);
    const WorkLimits limits = work_limits(max_work(opt));
    // Outputs are checked before the scenario is read: a bad path fails before any work.
    std::vector<OutputPath> paths;
    for (const char* o : {"--csv", "--json"})
      if (const auto path = opt.value(o)) paths.push_back({o, *path});
    check_output_paths(paths);
    const ScenarioLoad load =
        load_scenario_file(opt.positionals()[0], scenario_overrides(opt), {}, limits.aircraft_steps);
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep run: %s\n", load.error.c_str());
      return 2;
    }
    const bool compare = opt.has("--compare");
    if (const std::string e = flights_over_limit(load.scenario, compare ? 2 : 1, limits); !e.empty())
      throw UsageError{e};
    if (opt.has("--csv"))
      if (const std::string e = trace_over_limit(load.scenario, limits); !e.empty())
        throw UsageError{e};

    OutputFiles files(paths);
    std::ostream* csv = nullptr;
    std::ostream* json = nullptr;
    for (std::size_t k = 0; k < paths.size(); ++k)
      (paths[k].option == "--csv" ? csv : json) = &files.stream(k);
    const bool quiet = opt.has("--quiet") || files.any_to_stdout();

    nlohmann::json out;
    bool passed = true;
    if (compare) {
      Scenario base = load.scenario;
      base.opinion.enabled = false;
      Scenario with = load.scenario;
      with.opinion.enabled = true;
      ProgressBar bar_a("filter only", static_cast<long>(max_steps(base)), progress_style(quiet));
      const Summary a = run(base, {}, threads, progress_of(bar_a)).summary;
      ProgressBar bar_b("with opinions", static_cast<long>(max_steps(with)), progress_style(quiet));
      const Summary b = run(with, {}, threads, progress_of(bar_b)).summary;
      if (!quiet) {
        print_summary(stdout, a), std::fputc('\n', stdout);
        print_summary(stdout, b), std::fputc('\n', stdout);
        print_comparison(stdout, a, b);
      }
      out = {{"filter_only", outputs::summary_json(a)}, {"with_opinion", outputs::summary_json(b)}};
      passed = check_passed(a) && check_passed(b);
    } else {
      StepObserver observer;
      if (csv) {
        write_trace_header(*csv);
        observer = [&](const State& before, const StepOutput& step_out) {
          write_trace_rows(*csv, before, step_out.commands);
        };
      }
      ProgressBar bar(load.scenario.name, static_cast<long>(max_steps(load.scenario)),
                      progress_style(quiet));
      const Summary s = run(load.scenario, observer, threads, progress_of(bar)).summary;
      if (!quiet) print_summary(stdout, s);
      out = outputs::summary_json(s);
      passed = check_passed(s);
    }
    if (json) *json << out.dump(2) << "\n";
    files.commit();
    if (csv) note_written("run", opt.value("--csv").value_or(""), "trace CSV, one row per aircraft per step", opt.has("--quiet"));
    if (json) note_written("run", opt.value("--json").value_or(""), "summary JSON", opt.has("--quiet"));
    if (opt.has("--check") && !passed) {
      std::fprintf(stderr, "sidestep run: check failed (separation lost or an aircraft did "
                           "not arrive)\n");
      return 1;
    }
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep run: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
