#pragma once
// Progress of a simulation on stderr (a bar with the simulated time's share and the
// time left, on a terminal only; docs in app/progress_bar.h), as a StepObserver.
#include <string>

#include "core/run.h"
#include "progress_bar.h"

namespace sidestep::app {

// Moves bar every 100 steps (bar's total is max_steps), then calls inner if set.
inline StepObserver with_progress(ProgressBar& bar, StepObserver inner = {}) {
  return [&bar, inner = std::move(inner)](const State& before, const StepOutput& out) {
    if (before.step % 100 == 0) bar.update(static_cast<long>(before.step));
    if (inner) inner(before, out);
  };
}

}  // namespace sidestep::app
