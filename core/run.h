#pragma once
// A whole run: step until everyone has arrived or the duration is over.
#include <functional>
#include <memory>
#include <utility>

#include "aircraft_order.h"
#include "metrics.h"
#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

// Called after each step with the state before it and what the step decided.
using StepObserver = std::function<void(const State& before, const StepOutput& out)>;

// Called after each step with the steps taken so far: for progress displays, which need
// no copy of the state (an observer costs one per step).
using StepCounter = std::function<void(std::int64_t steps)>;

// Whether the observer wants the step taken from the state at `step` (steps taken) and
// `time` (s). A sampling observer (a recording, a trace of every k-th step) says no to
// the steps it would ignore; the run then neither copies the state for them nor, when
// it steps in another order than the file's, translates the state and output.
using StepWanted = std::function<bool(std::int64_t step, double time)>;

struct RunResult {
  Summary summary;
  State final_state;
};

// threads: how many threads step on (the result is the same for every count).
// wanted: which steps the observer is called for (all when empty).
RunResult run(const Scenario& s, const StepObserver& observer = {}, int threads = 1,
              const StepCounter& counter = {}, const StepWanted& wanted = {});

struct StepWork;  // core/simulation.h

// A run advanced piece by piece (render draws frame by frame while it simulates);
// run() is one advance to the end. The scenario must outlive it and not change. It
// steps a large scenario in the spatial order of its starts (core/aircraft_order.h);
// the states, outputs and summaries it gives are in the file's order, with the same
// bits as stepping in that order.
class SteppedRun {
 public:
  explicit SteppedRun(const Scenario& s, int threads = 1);
  ~SteppedRun();
  SteppedRun(SteppedRun&&) noexcept;
  SteppedRun& operator=(SteppedRun&&) = delete;

  // Everyone has arrived or the step bound is reached.
  bool done() const;
  // Steps while not done and the state's time is at most t (s, 1e-9 s slack, as
  // Recording::frame_at), so every state up to t has been stepped from and observed
  // (the steps `wanted` accepts, all when it is empty).
  void advance_to(double t, const StepObserver& observer = {}, const StepCounter& counter = {},
                  const StepWanted& wanted = {});
  const State& state() const;
  // Completes the summary with arrivals and warnings (once; call it when done).
  const Summary& finish();
  // The finished run, moved out.
  RunResult take();

 private:
  const Scenario* s_;      // as the file has it
  AircraftOrder order_;    // the order it is stepped in
  Scenario stepped_;       // s_ in that order, when it is not the file's
  const Scenario* run_;    // what is stepped: s_ or &stepped_
  RunResult result_;       // in the stepped order until finish() and take()
  std::unique_ptr<StepWork> work_;
  State before_;                         // the state before the step, in the file's order
  StepOutput file_output_;               // the step's output in the file's order
  mutable State file_state_;             // state() in the file's order
  mutable std::int64_t file_state_step_ = -1;  // the step file_state_ was made at
  std::int64_t steps_ = 0, max_steps_ = 0;
  bool finished_ = false;
};

// Number of steps a run of s takes at most.
std::int64_t max_steps(const Scenario& s);

}  // namespace sidestep
