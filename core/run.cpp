#include "run.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "simulation.h"
#include "symmetry.h"
#include "work_limits.h"

namespace sidestep {

std::int64_t max_steps(const Scenario& s) {
  // Checked scenarios have at most kMaxSteps; the clamp keeps the cast defined for any.
  return static_cast<std::int64_t>(std::min(step_bound(s), 9e18));
}

static void add_warnings(const Scenario& s, Summary& out) {
  if (s.model.noise_std == 0.0 && mirror_symmetric_pair(s))
    out.warnings.push_back(
        "exact mirror symmetry and zero noise: no symmetric deterministic rule can choose a "
        "side, so the aircraft may block until the time limit, or only rounding error "
        "picks the side; add noise (model.noise_std) or a bias");
  for (const AircraftSummary& a : out.aircraft) {
    if (a.arrived) continue;
    std::ostringstream msg;
    msg << "aircraft " << a.id << " (" << a.name << ") did not arrive within "
        << s.sim.duration << " s; it spent " << a.time_blocking << " s blocking";
    out.warnings.push_back(msg.str());
  }
}

SteppedRun::SteppedRun(const Scenario& s, int threads)
    : s_(&s), order_(spatial_order(s)),
      stepped_(order_.identity() ? Scenario{} : in_stepped_order(s, order_)),
      run_(order_.identity() ? s_ : &stepped_), result_{start_summary(*run_), initial_state(*run_)},
      work_(std::make_unique<StepWork>(threads, order_.file)), max_steps_(max_steps(s)) {
  fix_aircraft(*run_, *work_);
}

SteppedRun::~SteppedRun() = default;
SteppedRun::SteppedRun(SteppedRun&& other) noexcept
    : s_(other.s_), order_(std::move(other.order_)), stepped_(std::move(other.stepped_)),
      run_(order_.identity() ? s_ : &stepped_), result_(std::move(other.result_)),
      work_(std::move(other.work_)), before_(std::move(other.before_)),
      file_output_(std::move(other.file_output_)),
      file_state_(std::move(other.file_state_)), file_state_step_(other.file_state_step_),
      steps_(other.steps_), max_steps_(other.max_steps_), finished_(other.finished_) {}

bool SteppedRun::done() const { return steps_ >= max_steps_ || all_arrived(result_.final_state); }

const State& SteppedRun::state() const {
  if (order_.identity()) return result_.final_state;
  if (file_state_step_ != result_.final_state.step) {
    in_file_order(result_.final_state, order_, file_state_);
    file_state_step_ = result_.final_state.step;
  }
  return file_state_;
}

void SteppedRun::advance_to(double t, const StepObserver& observer, const StepCounter& counter,
                            const StepWanted& wanted) {
  State& st = result_.final_state;
  const bool reordered = !order_.identity();
  while (!done() && st.time <= t + 1e-9) {
    const bool observed = observer && (!wanted || wanted(st.step, st.time));
    // The state before the step, for the observer: in the file's order straight away.
    if (observed) in_file_order(st, order_, before_);  // a copy in file order
    step(*run_, st, *work_);
    ++steps_;
    accumulate(*run_, work_->output, result_.summary);
    if (counter) counter(st.step);
    if (!observed) continue;
    if (reordered) in_file_order(work_->output, order_, file_output_);
    observer(before_, reordered ? file_output_ : work_->output);
  }
}

const Summary& SteppedRun::finish() {
  if (!finished_) {
    finish_summary(result_.final_state, result_.summary);
    in_file_order(result_.summary, order_);
    add_warnings(*s_, result_.summary);
    finished_ = true;
  }
  return result_.summary;
}

RunResult SteppedRun::take() {
  finish();
  if (!order_.identity()) result_.final_state = in_file_order(result_.final_state, order_);
  return std::move(result_);
}

RunResult run(const Scenario& s, const StepObserver& observer, int threads,
              const StepCounter& counter, const StepWanted& wanted) {
  SteppedRun r(s, threads);
  r.advance_to(kInf, observer, counter, wanted);
  return r.take();
}

}  // namespace sidestep
