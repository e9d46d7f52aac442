#pragma once
// The options every command that loads a scenario shares: --set, --seed, --no-opinion.
#include <string>
#include <vector>

#include "options.h"

namespace sidestep::app {

// The option names, to pass to Options.
inline const std::vector<std::string> kScenarioFlags = {"--no-opinion"};
inline const std::vector<std::string> kScenarioValued = {"--seed"};
inline const std::vector<std::string> kScenarioRepeatable = {"--set"};

// The overrides for load_scenario_file, in order: --set ..., then --seed, --no-opinion.
std::vector<std::string> scenario_overrides(const Options& opt);

}  // namespace sidestep::app
