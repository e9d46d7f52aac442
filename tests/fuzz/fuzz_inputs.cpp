#include "fuzz_inputs.h"

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/scenario_io.h"
#include "core/sweep_csv.h"
#include "core/sweep_merge.h"
#include "core/sweep_spec.h"

namespace sidestep::fuzz {

namespace {

// Small enough that any crowd the limit admits is made in milliseconds.
constexpr double kFuzzWork = 1e5;  // aircraft-steps

void require(bool property) {
  if (!property) std::abort();
}

const char* kSpec = R"(name = "fuzz"
[sim]
duration = 10.0
[[aircraft]]
start = [10.0, -10.0]
target = [-10.0, 10.0]
[[aircraft]]
start = [0.0, -10.0]
target = [12.0, 4.0]
[sweep]
runs = 3
[[sweep.aircraft]]
id = 1
target_x = [10.0, 22.0]
)";

}  // namespace

void scenario_text(std::string_view text) {
  const ScenarioLoad load = parse_scenario(text, "fuzz.toml", {}, {}, kFuzzWork);
  if (load.ok()) {
    const std::string saved = to_toml(load.scenario);
    const ScenarioLoad back = parse_scenario(saved, "saved.toml", {}, {}, kFuzzWork);
    require(back.ok() && to_toml(back.scenario) == saved);
  }
  (void)parse_sweep_spec(std::string(text), "fuzz.toml", {}, kFuzzWork);
}

void set_lines(std::string_view text) {
  std::vector<std::string> sets;
  std::stringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line) && sets.size() < 64;) sets.push_back(line);
  (void)parse_scenario(kSpec, "fuzz.toml", sets, {"sweep"}, kFuzzWork);
  (void)parse_sweep_spec(kSpec, "fuzz.toml", sets, kFuzzWork);
}

void shard_csv(std::string_view text) {
  std::istringstream in{std::string(text)};
  const SweepCsvLoad load = read_sweep_csv(in, "fuzz.csv");
  if (!load.ok()) return;
  std::ostringstream once;
  write_sweep_csv(once, load.header, load.records, load.aircraft_count);
  std::istringstream again(once.str());
  const SweepCsvLoad back = read_sweep_csv(again, "again.csv");
  require(back.ok());
  std::ostringstream twice;
  write_sweep_csv(twice, back.header, back.records, back.aircraft_count);
  require(twice.str() == once.str());
  require(!merge_shards({{"a", load}, {"b", back}}).ok());  // one shard given twice
}

}  // namespace sidestep::fuzz
