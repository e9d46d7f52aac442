#pragma once
// Progress of a simulation on stderr (a bar with the simulated time's share and the
// time left, on a terminal only; docs in app/progress_bar.h), as a StepCounter.
#include <string>

#include "core/run.h"
#include "progress_bar.h"

namespace sidestep::app {

// Moves bar every 100 steps (bar's total is max_steps).
inline StepCounter progress_of(ProgressBar& bar) {
  return [&bar](std::int64_t steps) {
    if (steps % 100 == 0) bar.update(static_cast<long>(steps));
  };
}

}  // namespace sidestep::app
