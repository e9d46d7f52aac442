#pragma once
// Sweep summaries for people (their JSON: core/sweep_json.h), the per-run CSV
// file, and the progress bar.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/sweep.h"
#include "progress_bar.h"

namespace sidestep::app {

void print_sweep_summary(std::FILE* to, const SweepSummary& s);

// Runs the sweep, showing its progress in the given style.
std::vector<RunRecord> run_sweep_with_progress(const SweepSpec& spec, RunBlock block,
                                               int threads, const char* label, ProgressStyle style);

}  // namespace sidestep::app
