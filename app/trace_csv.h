#pragma once
// The per-step trace: one CSV row per aircraft per step (columns: docs/outputs.md).
#include <ostream>

#include "core/state.h"
#include "core/step_output.h"

namespace sidestep::app {

void write_trace_header(std::ostream& out);

// Rows for the state before a step and the commands decided from it.
void write_trace_rows(std::ostream& out, const State& before, const Commands& c);

}  // namespace sidestep::app
