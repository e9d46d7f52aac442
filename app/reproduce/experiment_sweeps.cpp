// Paper Sec. V: random encounters, each flown filter-only and with opinions.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "experiments.h"
#include "opinion_transient.h"

namespace sidestep::app::repro {

namespace {

struct Longest {
  double blocking = -1.0;  // s
  std::string sweep;
  SweepSpec spec;
  std::int64_t run = 0;
};

SweepRow sweep_row(const std::string& name, const SweepSpec& spec, std::int64_t runs, int threads,
                   Longest& longest, std::vector<RunRecord>* keep = nullptr) {
  std::vector<RunRecord> records = run_sweep(spec, 0, runs, threads);
  for (const RunRecord& rec : records)
    for (const AircraftOutcome& a : rec.aircraft)
      if (a.blocking_opinion > longest.blocking)
        longest = {a.blocking_opinion, name, spec, rec.run};
  SweepRow row{name, summarise(records)};
  if (keep) *keep = std::move(records);
  return row;
}

}  // namespace

SweepsResult sweeps_experiment(const Inputs& in) {
  SweepsResult r;
  r.runs = in.quick ? 40 : 200;
  r.threads = in.threads;
  SweepSpec paper = load_spec(in, "sweep-paper.toml");
  for (const AircraftDef& a : paper.base.aircraft) r.names.push_back(a.name), r.starts.push_back(a.start);
  r.draws = paper.draws;
  Longest longest;
  std::vector<RunRecord> first;
  const auto t0 = std::chrono::steady_clock::now();
  r.paper.push_back(sweep_row("sweep-paper, seed " + std::to_string(paper.seed), paper, r.runs, in.threads,
                              longest, &first));
  r.first_sweep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const RunRecord& rec : first)
    for (const AircraftOutcome& a : rec.aircraft)
      if (std::isfinite(sidestep::saving(a))) r.first_sweep_savings.push_back(sidestep::saving(a));
  std::sort(r.first_sweep_savings.begin(), r.first_sweep_savings.end());
  const unsigned long long last_seed = paper.seed + (in.quick ? 1 : 4);
  for (++paper.seed; paper.seed <= last_seed; ++paper.seed)
    r.paper.push_back(sweep_row("sweep-paper, seed " + std::to_string(paper.seed), paper, r.runs,
                                in.threads, longest));
  const SweepSpec wide = load_spec(in, "sweep-wide.toml");
  r.wide = sweep_row("sweep-wide, seed " + std::to_string(wide.seed), wide, r.runs, in.threads, longest);
  r.longest_sweep = longest.sweep, r.longest_run = longest.run, r.longest_blocking = longest.blocking;
  const Scenario drawn = with_opinion(draw_encounter(longest.spec, longest.run), true);
  r.longest_transient = opinion_transient(record_trace(drawn, 1));
  return r;
}

}  // namespace sidestep::app::repro
