#pragma once
// Scenario files (TOML, see docs/scenario-format.md): reading with errors that name
// the file, the line and the key; `--set` overrides; writing back.
#include <string>
#include <string_view>
#include <vector>

#include "params.h"
#include "work_limits.h"

namespace sidestep {

// Either a scenario or an error message "FILE:LINE: KEY: what was expected".
struct ScenarioLoad {
  Scenario scenario;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// overrides: "SECTION.KEY=VALUE" or "aircraft.N.KEY=VALUE", applied before checking,
// so an override is checked like the file itself and named in the error.
// extra_tables: top-level tables the caller reads itself (e.g. "sweep"); the scenario
// reader accepts and ignores them instead of calling them unknown.
// max_work: the most aircraft-steps one flight may take (core/work_limits.h), checked
// with every value before any [[generate]] crowd is made.
ScenarioLoad load_scenario_file(const std::string& path,
                                const std::vector<std::string>& overrides = {},
                                const std::vector<std::string>& extra_tables = {},
                                double max_work = kDefaultMaxWork);
ScenarioLoad parse_scenario(std::string_view text, const std::string& source_name,
                            const std::vector<std::string>& overrides = {},
                            const std::vector<std::string>& extra_tables = {},
                            double max_work = kDefaultMaxWork);

// The check that a loaded scenario is physically possible (radius > 0, dt > 0, at
// least two aircraft, start != target, no two starts closer than the radius).
// Returns an empty string when the scenario is valid.
std::string validate_scenario(const Scenario& s);

// Every key, with units as comments; parse_scenario(to_toml(s)) gives s back exactly.
std::string to_toml(const Scenario& s);

// Write text to path through a temporary file and a rename; an error message or "".
std::string write_file_atomically(const std::string& path, std::string_view text);

}  // namespace sidestep
