#pragma once
// One simulation step, in named stages (core/simulation.cpp): who interacts, then
// every aircraft decides its command from the state before the step only, then all
// integrate (RVO2's doStep). Aircraft order never changes the result.
#include <memory>

#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

struct StepScratch;  // core/step_scratch.h: the step's private working memory

// What the last step decided, and the scratch reused between steps to avoid
// allocation. The scratch owns the worker threads of the parallel step: every
// thread count gives the same bits.
struct StepWork {
  explicit StepWork(int threads = 1);
  ~StepWork();
  StepWork(StepWork&&) noexcept;
  StepWork& operator=(StepWork&&) noexcept;

  StepOutput output;
  std::unique_ptr<StepScratch> scratch;
};

// Advance the state by one step of s.sim.dt; work.output holds what it decided.
void step(const Scenario& s, State& st, StepWork& work);

}  // namespace sidestep
