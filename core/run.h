#pragma once
// A whole run: step until everyone has arrived or the duration is over.
#include <functional>

#include "metrics.h"
#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

// Called after each step with the state before it and what the step decided.
using StepObserver = std::function<void(const State& before, const StepOutput& out)>;

struct RunResult {
  Summary summary;
  State final_state;
};

// threads: how many threads step on (the result is the same for every count).
RunResult run(const Scenario& s, const StepObserver& observer = {}, int threads = 1);

// Number of steps a run of s takes at most.
std::int64_t max_steps(const Scenario& s);

}  // namespace sidestep
