// sidestep crowds: the conflict benchmark set of scenarios/crowds/, flown with opinions
// and with the filter alone, one table (docs/crowds.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "core/bridged_spells.h"
#include "core/crowd_table.h"
#include "core/run.h"
#include "core/runs_at_once.h"
#include "core/scenario_io.h"
#include "options.h"
#include "run_progress.h"
#include "seed_list.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep crowds [options]

Fly each case of the conflict benchmark set with opinions and with the safety filter
alone, and print one table: aircraft arrived, makespan over the longest straight-line
time, mean flight over straight, separation losses (steps and distinct pairs), closest
approach, longest blocking spell, infeasible aircraft-steps, ns per aircraft-step and
wall time. The cases (scenarios/crowds/ and scenarios/eight.toml):
  ring-8 ring-32 ring-250 ring-1000 streams-2 streams-4 merge dense-low dense-high eight

options:
  --only NAMES             the named cases only, comma-separated (e.g. ring-8,merge)
  --opinions-only          skip the filter-only runs
  --set SECTION.KEY=VALUE  override a value in every case (repeatable), e.g.
                           --set opinion.coupling=network
  --seeds LIST             fly every case once per seed (sim.seed), e.g. 1-8 or 1,3,5:
                           the table gains a seed column, and a line per case and model
                           gives the ranges over the seeds (at most 1000 seeds)
  --merge-gap S            also count each aircraft's blocking spells with breaks of at
                           most S seconds bridged (rounded to whole steps): two more
                           columns, the longest bridged spell and the aircraft with one of
                           1 s or more (docs/crowds.md)
  --threads T              step on T threads (default 1; the result is identical)
  --jobs J                 fly up to J runs at once, each on --threads threads (default
                           1; the results are identical, the wall times are then those
                           of J runs sharing the machine): for --seeds on many cores
  --json FILE              the rows as JSON ('-' for stdout)
  --scenarios DIR          the scenario folder (default: the source tree's scenarios/)
  --quiet                  no table on stdout, no progress on stderr
  --help                   this text

exit codes: 0 success, 2 bad usage or input.
)";

// The set, in the order of the table: {name, file under the scenario folder}.
struct CrowdCase {
  const char* name;
  const char* file;
};
constexpr CrowdCase kCases[] = {
    {"ring-8", "crowds/ring-8.toml"},       {"ring-32", "crowds/ring-32.toml"},
    {"ring-250", "crowds/ring-250.toml"},   {"ring-1000", "crowds/ring-1000.toml"},
    {"streams-2", "crowds/streams-2.toml"}, {"streams-4", "crowds/streams-4.toml"},
    {"merge", "crowds/merge.toml"},         {"dense-low", "crowds/dense-low.toml"},
    {"dense-high", "crowds/dense-high.toml"}, {"eight", "eight.toml"},
};

std::vector<CrowdCase> chosen_cases(const std::optional<std::string>& only) {
  if (!only) return {std::begin(kCases), std::end(kCases)};
  std::vector<CrowdCase> out;
  std::size_t start = 0;
  while (start <= only->size()) {
    const std::size_t comma = std::min(only->find(',', start), only->size());
    const std::string name = only->substr(start, comma - start);
    const auto c = std::find_if(std::begin(kCases), std::end(kCases),
                                [&](const CrowdCase& k) { return name == k.name; });
    if (c == std::end(kCases))
      throw UsageError{"--only: no case named '" + name + "' (sidestep crowds --help)"};
    out.push_back(*c);
    start = comma + 1;
  }
  return out;
}

// A case as read for one seed, and the rows it gives: one with opinions, one with the filter
// alone (a copy each only while it flies: --seeds 1-1000 keeps a thousand scenarios).
struct Flight {
  const CrowdCase* c;
  Scenario s;
};
struct Job {
  const Flight* flight;
  bool opinion;
};

// merge_gap: s, the breaks to bridge in a second count of the spells (none when empty).
CrowdRow fly(const Job& job, int threads, const StepCounter& counter,
             std::optional<double> merge_gap) {
  Scenario s = job.flight->s;
  s.opinion.enabled = job.opinion;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<BridgedSpells> spells;
  StepObserver observer;  // an observer costs a copy of the state per step: only when asked
  if (merge_gap) {
    spells = bridged_spells(s.aircraft.size(), bridge_steps(*merge_gap, s.sim.dt));
    observer = [&](const State&, const StepOutput& out) {
      add_step(*spells, out.commands.mode, s.sim.dt);
    };
  }
  const RunResult r = run(s, observer, threads, counter);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CrowdRow row = crowd_row(job.flight->c->name, s, r.summary, wall);
  if (spells) add_bridged(row, *spells, s.sim.dt);
  return row;
}

// Where each case's longest spell with opinions is (over its seeds: the first seed's of
// equal spells), and the command that prints it.
void print_longest_spells(std::FILE* to, const std::vector<CrowdCase>& cases,
                          const std::vector<CrowdRow>& rows, const std::string& dir, bool seeds) {
  bool first = true;
  for (const CrowdCase& c : cases) {
    const CrowdRow* longest = nullptr;
    for (const CrowdRow& r : rows)
      if (r.opinion && r.longest_blocking_aircraft >= 0 && r.case_name == c.name &&
          (!longest || r.longest_blocking > longest->longest_blocking))
        longest = &r;
    if (!longest) continue;
    if (first)
      std::fprintf(to, "\nthe longest spell with opinions (sidestep inspect FILE --longest%s):\n",
                   seeds ? " --seed S" : "");
    first = false;
    const std::string seed = seeds ? ", seed " + std::to_string(longest->seed) : "";
    std::fprintf(to, "  %-11s %.2f s, aircraft %d from %.2f s%s  (%s/%s)\n", c.name,
                 longest->longest_blocking, longest->longest_blocking_aircraft,
                 longest->longest_blocking_start, seed.c_str(), dir.c_str(), c.file);
  }
}

// One after the other, each with its own progress bar (name_seed: the bar names the seed).
std::vector<CrowdRow> fly_in_turn(const std::vector<Job>& jobs, int threads, ProgressStyle style,
                                  bool name_seed, std::optional<double> merge_gap) {
  std::vector<CrowdRow> rows;
  for (const Job& j : jobs) {
    const Scenario& s = j.flight->s;
    const std::string seed = name_seed ? " seed " + std::to_string(s.sim.seed) : "";
    ProgressBar bar(std::string(j.flight->c->name) + seed + (j.opinion ? " opinions" : " filter"),
                    static_cast<long>(max_steps(s)), style);
    rows.push_back(fly(j, threads, progress_of(bar), merge_gap));
  }
  return rows;
}

// Up to at_once runs at a time, the most aircraft-steps first (so that ring-1000 does not
// start last), under one progress bar over all their aircraft-steps.
std::vector<CrowdRow> fly_at_once(const std::vector<Job>& jobs, int threads, int at_once,
                                  ProgressStyle style, std::optional<double> merge_gap) {
  auto aircraft = [&](std::size_t k) { return static_cast<long>(jobs[k].flight->s.aircraft.size()); };
  // Each run's aircraft-steps at most (a checked scenario's are at most the work limit).
  std::vector<long> work(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k)
    work[k] = aircraft(k) * static_cast<long>(max_steps(jobs[k].flight->s));
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  const long total = std::accumulate(work.begin(), work.end(), 0L);
  ProgressBar bar("crowds: " + std::to_string(jobs.size()) + " runs, " + std::to_string(at_once) +
                      " at once, aircraft-steps",
                  total, style);
  std::mutex bar_mutex;
  std::atomic<long> done{0};
  auto advance = [&](long by) {
    const long now = done.fetch_add(by) + by;
    if (bar_mutex.try_lock()) {  // a busy bar skips this update, not the count
      bar.update(now);
      bar_mutex.unlock();
    }
  };
  std::vector<CrowdRow> rows(jobs.size());
  run_at_once(order.size(), at_once, [&](std::size_t n) {
    const std::size_t k = order[n];
    long counted = 0;  // of this run's aircraft-steps
    const StepCounter counter = [&](std::int64_t steps) {
      if (steps % 100 != 0) return;
      const long now = aircraft(k) * static_cast<long>(steps);
      advance(now - counted);
      counted = now;
    };
    rows[k] = fly(jobs[k], threads, counter, merge_gap);
    rows[k].runs_at_once = at_once;
    advance(work[k] - counted);  // a run that ended early: the steps it did not need
  });
  bar.update(total);
  return rows;
}

// --seeds, checked against a seed given by --set as well.
std::vector<std::optional<unsigned long long>> chosen_seeds(const Options& opt) {
  const std::optional<std::string> list = opt.value("--seeds");
  if (!list) return {std::nullopt};  // the files' own (or --set's)
  for (const std::string& v : opt.values("--set"))
    if (v.rfind("sim.seed=", 0) == 0) throw UsageError{"--seeds: and --set sim.seed= both given"};
  std::vector<std::optional<unsigned long long>> out;
  for (unsigned long long s : parse_seed_list("--seeds", *list)) out.emplace_back(s);
  return out;
}

}  // namespace

int crowds_command(const Args& args) {
  try {
    const Options opt(args, {"--opinions-only", "--quiet", "--help"},
                      {"--only", "--threads", "--jobs", "--json", "--scenarios", "--seeds",
                       "--merge-gap"},
                      {"--set"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!opt.positionals().empty())
      throw UsageError{"unexpected argument '" + opt.positionals()[0] + "' (sidestep crowds --help)"};
    const long long threads = opt.integer("--threads", 1).value_or(1);
    if (threads > 256) throw UsageError{"--threads: at most 256"};
    const long long at_once = opt.integer("--jobs", 1).value_or(1);
    if (at_once > 256) throw UsageError{"--jobs: at most 256"};
    const std::optional<std::string> json_path = opt.value("--json");
    if (json_path && json_path->empty()) throw UsageError{"--json: an empty path"};
    const std::string dir = opt.value("--scenarios").value_or(SIDESTEP_SCENARIOS);
    const bool quiet = opt.has("--quiet");
    const std::vector<CrowdCase> cases = chosen_cases(opt.value("--only"));
    const std::vector<std::optional<unsigned long long>> seeds = chosen_seeds(opt);
    const std::optional<double> merge_gap = opt.number("--merge-gap", 0.0);

    // Every file is read and checked before anything flies, once per seed (a generated
    // crowd may depend on it).
    std::vector<Flight> flights;
    for (const CrowdCase& c : cases) {
      for (const auto& seed : seeds) {
        std::vector<std::string> overrides = opt.values("--set");
        if (seed) overrides.push_back("sim.seed=" + std::to_string(*seed));
        const ScenarioLoad load = load_scenario_file(dir + "/" + c.file, overrides);
        if (!load.ok()) {
          std::fprintf(stderr, "sidestep crowds: %s\n", load.error.c_str());
          return 2;
        }
        flights.push_back({&c, load.scenario});
      }
    }
    std::vector<Job> jobs;  // in the order of the table
    for (const Flight& f : flights) {
      jobs.push_back({&f, true});
      if (!opt.has("--opinions-only")) jobs.push_back({&f, false});
    }
    const ProgressStyle style = progress_style(quiet);
    const std::vector<CrowdRow> rows =
        at_once > 1 ? fly_at_once(jobs, static_cast<int>(threads), static_cast<int>(at_once), style, merge_gap)
                    : fly_in_turn(jobs, static_cast<int>(threads), style, seeds.size() > 1, merge_gap);
    if (!quiet) {
      std::fputs(crowd_table_text(rows).c_str(), stdout);
      std::fputs(crowd_seed_summary_text(rows).c_str(), stdout);
      print_longest_spells(stdout, cases, rows, dir, seeds.size() > 1);
    }
    if (json_path) {
      const std::string text = crowd_rows_json(rows).dump(2) + "\n";
      if (*json_path == "-") {
        std::fputs(text.c_str(), stdout);
      } else if (const std::string e = write_file_atomically(*json_path, text); !e.empty()) {
        std::fprintf(stderr, "sidestep crowds: %s\n", e.c_str());
        return 2;
      }
    }
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep crowds: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
