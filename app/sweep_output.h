#pragma once
// Sweep summaries as JSON (CLI.md keys) and for people; the progress bar.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sweep.h"

namespace sidestep::app {

nlohmann::json sweep_json(const SweepSummary& s);

void print_sweep_summary(std::FILE* to, const SweepSummary& s);

// Runs the sweep, drawing a progress bar on stderr when it is a terminal.
std::vector<RunRecord> run_sweep_with_progress(const SweepSpec& spec, RunBlock block,
                                               int threads, const char* label);

}  // namespace sidestep::app
