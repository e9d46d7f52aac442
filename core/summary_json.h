#pragma once
// A run's summary as JSON: what `sidestep run --json` writes (keys: docs/outputs.md)
// and the Python module's RunResult.summary.
#include <nlohmann/json.hpp>

#include "core/metrics.h"

namespace sidestep::outputs {

nlohmann::json summary_json(const Summary& s);

}  // namespace sidestep::outputs
