#pragma once
// One simulation step, in named stages (core/simulation.cpp): who interacts, then
// every aircraft decides its command from the state before the step only, then all
// integrate (RVO2's doStep). Aircraft order never changes the result.
#include <memory>
#include <vector>

#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

struct StepScratch;  // core/step_scratch.h: the step's private working memory

// What the last step decided, and the scratch reused between steps to avoid
// allocation. The scratch owns the worker threads of the parallel step: every
// thread count gives the same bits.
struct StepWork {
  // file_index[i]: the index in the scenario's file of the i-th aircraft stepped, when
  // SteppedRun steps them in another order (core/aircraft_order.h); empty: the same.
  // It keys the noise streams and orients and orders each aircraft's pairs, so the
  // bits do not depend on the order the aircraft are stepped in.
  explicit StepWork(int threads = 1, std::vector<int> file_index = {});
  ~StepWork();
  StepWork(StepWork&&) noexcept;
  StepWork& operator=(StepWork&&) noexcept;

  StepOutput output;
  std::unique_ptr<StepScratch> scratch;
};

// Advance the state by one step of s.sim.dt; work.output holds what it decided.
void step(const Scenario& s, State& st, StepWork& work);

// Copies the aircraft's constants of s (targets, speeds, biases, opinion flags) into
// work once, so that its steps stop reading them from s.aircraft every step (a stream
// of 100 bytes per aircraft-step from memory at a million aircraft). Then s.aircraft
// must not change while work steps it: SteppedRun's scenario is fixed; the editor,
// which edits aircraft between steps, does not call this.
void fix_aircraft(const Scenario& s, StepWork& work);

}  // namespace sidestep
