#pragma once
// A whole run: step until everyone has arrived or the duration is over.
#include <functional>
#include <memory>
#include <utility>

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

struct StepWork;  // core/simulation.h

// A run advanced piece by piece (render draws frame by frame while it simulates);
// run() is one advance to the end. The scenario must outlive it.
class SteppedRun {
 public:
  explicit SteppedRun(const Scenario& s, int threads = 1);
  ~SteppedRun();
  SteppedRun(SteppedRun&&) noexcept;
  SteppedRun& operator=(SteppedRun&&) = delete;

  // Everyone has arrived or the step bound is reached.
  bool done() const;
  // Steps while not done and the state's time is at most t (s, 1e-9 s slack, as
  // Recording::frame_at), so every state up to t has been stepped from and observed.
  void advance_to(double t, const StepObserver& observer = {});
  const State& state() const { return result_.final_state; }
  // Completes the summary with arrivals and warnings (once; call it when done).
  const Summary& finish();
  // The finished run, moved out.
  RunResult take() {
    finish();
    return std::move(result_);
  }

 private:
  const Scenario* s_;
  RunResult result_;
  std::unique_ptr<StepWork> work_;
  State before_;
  std::int64_t steps_ = 0, max_steps_ = 0;
  bool finished_ = false;
};

// Number of steps a run of s takes at most.
std::int64_t max_steps(const Scenario& s);

}  // namespace sidestep
