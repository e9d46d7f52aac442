// sidestep crowds: the conflict benchmark set of scenarios/crowds/, flown with opinions
// and with the filter alone, one table (docs/crowds.md).
#include <algorithm>
#include <chrono>
#include <optional>
#include <cstdio>
#include <string>
#include <vector>

#include "commands.h"
#include "core/crowd_table.h"
#include "core/run.h"
#include "core/scenario_io.h"
#include "options.h"
#include "run_progress.h"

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
  --threads T              step on T threads (default 1; the result is identical)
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

CrowdRow fly(const CrowdCase& c, const Scenario& s, int threads, bool quiet) {
  const std::int64_t steps = max_steps(s);
  ProgressBar bar(std::string(c.name) + (s.opinion.enabled ? " opinions" : " filter"),
                  static_cast<long>(steps), progress_style(quiet));
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = run(s, {}, threads, progress_of(bar));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return crowd_row(c.name, s, r.summary, wall);
}

// Where each case's longest spell with opinions is, and the command that prints it.
void print_longest_spells(std::FILE* to, const std::vector<CrowdCase>& cases,
                          const std::vector<CrowdRow>& rows, const std::string& dir) {
  bool first = true;
  for (const CrowdRow& r : rows) {
    if (!r.opinion || r.longest_blocking_aircraft < 0) continue;
    if (first) std::fprintf(to, "\nthe longest spell with opinions (sidestep inspect FILE --longest):\n");
    first = false;
    std::string file = r.case_name;
    for (const CrowdCase& c : cases)
      if (c.name == r.case_name) file = dir + "/" + c.file;
    std::fprintf(to, "  %-11s %.2f s, aircraft %d from %.2f s  (%s)\n", r.case_name.c_str(),
                 r.longest_blocking, r.longest_blocking_aircraft, r.longest_blocking_start, file.c_str());
  }
}

}  // namespace

int crowds_command(const Args& args) {
  try {
    const Options opt(args, {"--opinions-only", "--quiet", "--help"},
                      {"--only", "--threads", "--json", "--scenarios"}, {"--set"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!opt.positionals().empty())
      throw UsageError{"unexpected argument '" + opt.positionals()[0] + "' (sidestep crowds --help)"};
    const long long threads = opt.integer("--threads", 1).value_or(1);
    if (threads > 256) throw UsageError{"--threads: at most 256"};
    const std::optional<std::string> json_path = opt.value("--json");
    if (json_path && json_path->empty()) throw UsageError{"--json: an empty path"};
    const std::string dir = opt.value("--scenarios").value_or(SIDESTEP_SCENARIOS);
    const bool quiet = opt.has("--quiet");
    const std::vector<CrowdCase> cases = chosen_cases(opt.value("--only"));

    // Every file is read and checked before anything flies.
    std::vector<Scenario> scenarios;
    for (const CrowdCase& c : cases) {
      const ScenarioLoad load = load_scenario_file(dir + "/" + c.file, opt.values("--set"));
      if (!load.ok()) {
        std::fprintf(stderr, "sidestep crowds: %s\n", load.error.c_str());
        return 2;
      }
      scenarios.push_back(load.scenario);
    }
    std::vector<CrowdRow> rows;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      Scenario s = scenarios[k];
      s.opinion.enabled = true;
      rows.push_back(fly(cases[k], s, static_cast<int>(threads), quiet));
      if (opt.has("--opinions-only")) continue;
      s.opinion.enabled = false;
      rows.push_back(fly(cases[k], s, static_cast<int>(threads), quiet));
    }
    if (!quiet) {
      std::fputs(crowd_table_text(rows).c_str(), stdout);
      print_longest_spells(stdout, cases, rows, dir);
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
