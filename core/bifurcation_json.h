#pragma once
// The bifurcation diagram's input and output, for `sidestep bifurcation` and the
// Python module: the opinion parameters after --set (checked like a scenario
// file's) and the diagram as JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bifurcation.h"

namespace sidestep::outputs {

// The model's opinion parameters with "opinion.KEY=VALUE" overrides applied; on bad
// input, error names the override and the key.
OpinionParams bifurcation_params(const std::vector<std::string>& sets, std::string& error);

// What `sidestep bifurcation --json` writes.
nlohmann::json bifurcation_json(const OpinionParams& p, const BifurcationDiagram& d,
                                double u_low, double u_high);

}  // namespace sidestep::outputs
