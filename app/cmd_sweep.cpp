// sidestep sweep SPEC: Monte Carlo encounters; sidestep merge: join shards.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "commands.h"
#include "core/atomic_file.h"
#include "core/sweep_csv.h"
#include "core/sweep_spec.h"
#include "options.h"
#include "core/sweep_json.h"
#include "output_note.h"
#include "summary_output.h"
#include "sweep_output.h"

namespace sidestep::app {

namespace {

constexpr const char* kSweepHelp = R"(usage: sidestep sweep SPEC [options]

Monte Carlo encounters. SPEC is a scenario file with a [sweep] table saying how
each run draws starts and targets (docs/sweep-format.md). Every run is flown
twice with the same noise seed: the filter only, then with opinions. Run k's
draws and noise depend only on the sweep seed and k, so the results are the same
for any --threads and any --shard split.

options:
  --runs N                 number of runs (default: sweep.runs of the spec)
  --seed N                 override sweep.seed
  --threads T              worker threads (default: the number of cores)
  --shard K/N              only runs of block K of N (1 <= K <= N); join the
                           shards' CSV files with `sidestep merge`
  --set SECTION.KEY=VALUE  override a scenario value (repeatable), as for run
  --csv FILE               one row per run (needed by merge)
  --json FILE              the summary as JSON ('-' for stdout)
  --quiet                  no summary on stdout, no progress bar, no "wrote" lines
  --help                   this text

Progress shows on stderr when it is a terminal; each file written is named on stderr.
exit codes: 0 success, 2 bad usage or input.
)";

constexpr const char* kMergeHelp = R"(usage: sidestep merge SHARD.csv... [--json FILE] [--csv FILE]

Join the per-run CSV files of `sidestep sweep --shard K/N` runs into the
whole sweep: the merged CSV and JSON equal those of the unsharded sweep exactly.
Fails (exit 2) if the shards come from different sweeps, overlap or leave a gap.

options:
  --csv FILE    the merged per-run CSV
  --json FILE   the summary as JSON ('-' for stdout)
  --quiet       no summary on stdout, no "wrote" lines on stderr
  --help        this text
)";

struct Shard {
  int k = 1, n = 1;
};

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used_k = 0, used_n = 0;
    const int k = std::stoi(text.substr(0, slash), &used_k);
    const int n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 1 || k > n)
      throw std::invalid_argument("");
    return {k, n};
  } catch (const std::exception&) {
    throw UsageError{"--shard: expected K/N with 1 <= K <= N, got '" + text + "'"};
  }
}

int write_outputs(const Options& opt, const char* cmd, const SweepSummary& summary,
                  nlohmann::json json, const std::vector<RunRecord>& records,
                  std::size_t aircraft) {
  const bool quiet = opt.has("--quiet");
  if (const auto path = opt.value("--csv")) {
    if (const std::string err = write_sweep_csv_file(*path, records, aircraft); !err.empty()) {
      std::fprintf(stderr, "sidestep %s: %s\n", cmd, err.c_str());
      return 2;
    }
    note_written(cmd, *path, std::to_string(records.size()) + " runs, one row each", quiet);
  }
  const std::string json_path = opt.value("--json").value_or("");
  if (!quiet && json_path != "-") print_sweep_summary(stdout, summary);
  if (!json_path.empty()) {
    if (const std::string err = write_json(json_path, json); !err.empty()) {
      std::fprintf(stderr, "sidestep %s: %s\n", cmd, err.c_str());
      return 2;
    }
    note_written(cmd, json_path, "summary JSON", quiet);
  }
  return 0;
}

// Outputs are checked writable before a long sweep, so a typo fails fast.
void check_writable(const Options& opt) {
  for (const char* o : {"--csv", "--json"}) {
    const auto path = opt.value(o);
    if (!path || *path == "-") continue;
    AtomicFile probe(*path);  // removed again: never committed
    if (!probe.ok()) throw UsageError{*path + ": cannot write the output file"};
  }
}

}  // namespace

int sweep_command(const Args& args) {
  try {
    const Options opt(args, {"--quiet", "--help"},
                      {"--runs", "--seed", "--threads", "--shard", "--csv", "--json"}, {"--set"});
    if (opt.has("--help")) {
      std::fputs(kSweepHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1)
      throw UsageError{"expected one sweep spec file (sidestep sweep --help)"};
    SweepSpecLoad load = load_sweep_spec(opt.positionals()[0], opt.values("--set"));
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep sweep: %s\n", load.error.c_str());
      return 2;
    }
    SweepSpec& spec = load.spec;
    if (const auto runs = opt.integer("--runs", 1)) spec.runs = *runs;
    if (const auto seed = opt.integer("--seed", 0))
      spec.seed = static_cast<unsigned long long>(*seed);
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = static_cast<int>(opt.integer("--threads", 1).value_or(cores));
    const Shard shard = parse_shard(opt.value("--shard").value_or("1/1"));
    check_writable(opt);

    const RunBlock block = shard_block(spec.runs, shard.k, shard.n);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<RunRecord> records =
        run_sweep_with_progress(spec, block, threads, "sweep", progress_style(opt.has("--quiet")));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const SweepSummary summary = summarise(records);
    const nlohmann::json json = outputs::sweep_shard_json(summary, spec, shard.k, shard.n);
    std::fprintf(stderr, "sidestep sweep: %lld runs (%lld simulations) in %.3f s on %d thread%s\n",
                 static_cast<long long>(records.size()),
                 static_cast<long long>(2 * records.size()), seconds, threads, threads == 1 ? "" : "s");
    return write_outputs(opt, "sweep", summary, json, records, spec.base.aircraft.size());
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep sweep: %s\n", e.message.c_str());
    return 2;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sidestep sweep: %s: %s\n", args.empty() ? "" : args[0].c_str(),
                 e.what());
    return 2;
  }
}

int merge_command(const Args& args) {
  try {
    const Options opt(args, {"--quiet", "--help"}, {"--csv", "--json"});
    if (opt.has("--help")) {
      std::fputs(kMergeHelp, stdout);
      return 0;
    }
    if (opt.positionals().empty())
      throw UsageError{"expected the shards' CSV files (sidestep merge --help)"};
    std::vector<RunRecord> all;
    std::size_t aircraft = 0;
    for (const std::string& path : opt.positionals()) {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw UsageError{path + ": cannot open the shard CSV"};
      SweepCsvLoad shard = read_sweep_csv(in, path);
      if (!shard.ok()) throw UsageError{shard.error};
      if (!all.empty() && (shard.aircraft_count != aircraft ||
                           (!shard.records.empty() &&
                            shard.records.front().sweep_seed != all.front().sweep_seed)))
        throw UsageError{path + ": comes from another sweep (seed or aircraft count differ)"};
      if (all.empty()) aircraft = shard.aircraft_count;
      for (RunRecord& r : shard.records) {
        if (!all.empty() && r.sweep_seed != all.front().sweep_seed)
          throw UsageError{path + ": mixes runs of different sweep seeds"};
        all.push_back(std::move(r));
      }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].run != static_cast<std::int64_t>(i))
        throw UsageError{"run " + std::to_string(i) +
                         (all[i].run < static_cast<std::int64_t>(i) ? " appears twice"
                                                                    : " is missing") +
                         " in the shards (overlapping or missing shard?)"};
    check_writable(opt);
    const SweepSummary summary = summarise(all);
    return write_outputs(opt, "merge", summary, outputs::sweep_json(summary), all, aircraft);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep merge: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
