#include "scenario_options.h"

namespace sidestep::app {

std::vector<std::string> scenario_overrides(const Options& opt) {
  std::vector<std::string> overrides = opt.values("--set");
  if (const auto seed = opt.integer("--seed", 0))
    overrides.push_back("sim.seed=" + std::to_string(*seed));
  if (opt.has("--no-opinion")) overrides.push_back("opinion.enabled=false");
  return overrides;
}

}  // namespace sidestep::app
