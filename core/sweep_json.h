#pragma once
// Sweep summaries as JSON (docs/sweep-format.md, "Outputs"): what `sidestep sweep`
// and `sidestep merge` write with --json, and the Python module's sweep().summary.
#include <nlohmann/json.hpp>

#include "core/sweep.h"

namespace sidestep::outputs {

nlohmann::json sweep_json(const SweepSummary& s);

// What `sweep --json` writes for shard k of n (1 of 1: the whole sweep) of spec: the
// summary, the spec's seed (also for an empty shard) and, for a shard, "shard": "K/N"
// and runs_total.
nlohmann::json sweep_shard_json(const SweepSummary& s, const SweepSpec& spec, int k, int n);

}  // namespace sidestep::outputs
