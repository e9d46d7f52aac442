#include "scenario_options.h"

namespace sidestep::app {

std::vector<std::string> scenario_overrides(const Options& opt) {
  std::vector<std::string> overrides = opt.values("--set");
  if (const auto seed = opt.integer("--seed", 0))
    overrides.push_back("sim.seed=" + std::to_string(*seed));
  if (opt.has("--no-opinion")) overrides.push_back("opinion.enabled=false");
  return overrides;
}

Options with_scenario_options(const Args& args, std::vector<std::string> flags,
                              std::vector<std::string> valued) {
  flags.insert(flags.end(), kScenarioFlags.begin(), kScenarioFlags.end());
  valued.insert(valued.end(), kScenarioValued.begin(), kScenarioValued.end());
  return Options(args, flags, valued, kScenarioRepeatable);
}

}  // namespace sidestep::app
