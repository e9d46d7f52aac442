#pragma once
// The options every command that loads a scenario shares: --set, --seed, --no-opinion.
#include <string>
#include <vector>

#include "commands.h"
#include "options.h"

namespace sidestep::app {

// The option names, to pass to Options.
inline const std::vector<std::string> kScenarioFlags = {"--no-opinion"};
inline const std::vector<std::string> kScenarioValued = {"--seed"};
inline const std::vector<std::string> kScenarioRepeatable = {"--set"};

// The overrides for load_scenario_file, in order: --set ..., then --seed, --no-opinion.
std::vector<std::string> scenario_overrides(const Options& opt);

// A command's options with the scenario options above added to its own flags and
// valued options (for commands that take one scenario file and its overrides).
Options with_scenario_options(const Args& args, std::vector<std::string> flags,
                              std::vector<std::string> valued);

}  // namespace sidestep::app
