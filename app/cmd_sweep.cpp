// sidestep sweep SPEC: Monte Carlo encounters; sidestep merge: join shards.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "commands.h"
#include "core/sweep_csv.h"
#include "core/sweep_json.h"
#include "core/sweep_merge.h"
#include "core/sweep_spec.h"
#include "options.h"
#include "output_files.h"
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
  --csv FILE               one row per run, under a header naming the sweep and
                           the shard (needed by merge)
  --json FILE              the summary as JSON ('-' is standard output for both)
  --max-work N             accept up to N aircraft-steps (default 1e10;
                           docs/reliability.md)
  --quiet                  no summary on stdout, no progress bar, no "wrote" lines
  --help                   this text

Progress shows on stderr when it is a terminal; each file written is named on stderr.
exit codes: 0 success, 2 bad usage or input.
)";

constexpr const char* kMergeHelp = R"(usage: sidestep merge SHARD.csv... [--json FILE] [--csv FILE]

Join the per-run CSV files of `sidestep sweep --shard K/N` runs into the
whole sweep: the merged CSV and JSON equal those of the unsharded sweep exactly.
Fails (exit 2) if the shards come from different sweeps (spec, --set, seed,
runs or shard count differ), a shard is given twice or missing (named by
number), or a file is truncated.

options:
  --csv FILE    the merged per-run CSV
  --json FILE   the summary as JSON ('-' is standard output for both)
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
    if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 1 || k > n ||
        n > kMaxShards)
      throw std::invalid_argument("");
    return {k, n};
  } catch (const std::exception&) {
    throw UsageError{"--shard: expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) +
                     ", got '" + text + "'"};
  }
}

// --csv and --json, checked and opened before any work.
std::vector<OutputPath> output_paths(const Options& opt) {
  std::vector<OutputPath> paths;
  for (const char* o : {"--csv", "--json"})
    if (const auto path = opt.value(o)) paths.push_back({o, *path});
  return paths;
}

void write_outputs(const char* cmd, const Options& opt, OutputFiles& files,
                   const SweepSummary& summary, const nlohmann::json& json,
                   const ShardHeader& header, const std::vector<RunRecord>& records,
                   std::size_t aircraft) {
  const std::vector<OutputPath> paths = output_paths(opt);
  if (!opt.has("--quiet") && !files.any_to_stdout()) print_sweep_summary(stdout, summary);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (paths[k].option == std::string("--csv"))
      write_sweep_csv(files.stream(k), header, records, aircraft);
    else
      files.stream(k) << json.dump(2) << "\n";
  }
  files.commit();
  for (const OutputPath& p : paths)
    note_written(cmd, p.path,
                 p.option == "--csv" ? std::to_string(records.size()) + " runs, one row each"
                                     : "summary JSON",
                 opt.has("--quiet"));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError{path + ": cannot open the sweep spec"};
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

int sweep_command(const Args& args) {
  try {
    const Options opt(args, {"--quiet", "--help"},
                      {"--runs", "--seed", "--threads", "--shard", "--csv", "--json", "--max-work"},
                      {"--set"});
    if (opt.has("--help")) {
      std::fputs(kSweepHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1)
      throw UsageError{"expected one sweep spec file (sidestep sweep --help)"};
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = thread_count(opt, cores);
    const Shard shard = parse_shard(opt.value("--shard").value_or("1/1"));
    const WorkLimits limits = work_limits(max_work(opt));
    check_output_paths(output_paths(opt));
    const std::string& path = opt.positionals()[0];
    const std::string text = read_text(path);
    SweepSpecLoad load = parse_sweep_spec(text, path, opt.values("--set"), limits.aircraft_steps);
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep sweep: %s\n", load.error.c_str());
      return 2;
    }
    SweepSpec& spec = load.spec;
    if (const auto runs = opt.integer("--runs", 1)) spec.runs = *runs;
    if (const auto seed = opt.integer("--seed", 0))
      spec.seed = static_cast<unsigned long long>(*seed);
    const RunBlock block = shard_block(spec.runs, shard.k, shard.n);
    if (const std::string e = sweep_block_over_limit(spec.base, block.last - block.first, limits);
        !e.empty())
      throw UsageError{"--runs " + std::to_string(spec.runs) + ": " + e};
    OutputFiles files(output_paths(opt));

    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<RunRecord> records =
        run_sweep_with_progress(spec, block, threads, "sweep", progress_style(opt.has("--quiet")));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    SweepSummary summary = summarise(records);
    summary.seed = spec.seed;  // also for an empty shard
    const nlohmann::json json = outputs::sweep_shard_json(summary, spec, shard.k, shard.n);
    std::fprintf(stderr, "sidestep sweep: %lld runs (%lld simulations) in %.3f s on %d thread%s\n",
                 static_cast<long long>(records.size()),
                 static_cast<long long>(2 * records.size()), seconds, threads, threads == 1 ? "" : "s");
    ShardHeader header;
    header.spec = path, header.spec_hash = text_hash(text), header.sets = opt.values("--set");
    header.seed = spec.seed, header.runs = spec.runs, header.shard = shard.k, header.shards = shard.n;
    write_outputs("sweep", opt, files, summary, json, header, records, spec.base.aircraft.size());
    return 0;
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
    check_output_paths(output_paths(opt));
    std::vector<ShardFile> shards;
    for (const std::string& path : opt.positionals()) {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw UsageError{path + ": cannot open the shard CSV"};
      SweepCsvLoad shard = read_sweep_csv(in, path);
      if (!shard.ok()) throw UsageError{shard.error};
      shards.push_back({path, std::move(shard)});
    }
    const MergedSweep merged = merge_shards(shards);
    if (!merged.ok()) throw UsageError{merged.error};
    OutputFiles files(output_paths(opt));
    SweepSummary summary = summarise(merged.records);
    summary.seed = merged.header.seed;
    write_outputs("merge", opt, files, summary, outputs::sweep_json(summary), merged.header, merged.records,
                  merged.aircraft_count);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep merge: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
