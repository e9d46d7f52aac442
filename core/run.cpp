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
    : s_(&s), result_{start_summary(s), initial_state(s)},
      work_(std::make_unique<StepWork>(threads)), max_steps_(max_steps(s)) {}

SteppedRun::~SteppedRun() = default;
SteppedRun::SteppedRun(SteppedRun&&) noexcept = default;

bool SteppedRun::done() const { return steps_ >= max_steps_ || all_arrived(result_.final_state); }

void SteppedRun::advance_to(double t, const StepObserver& observer) {
  State& st = result_.final_state;
  while (!done() && st.time <= t + 1e-9) {
    if (observer) before_ = st;
    step(*s_, st, *work_);
    ++steps_;
    accumulate(*s_, work_->output, result_.summary);
    if (observer) observer(before_, work_->output);
  }
}

const Summary& SteppedRun::finish() {
  if (!finished_) {
    finish_summary(result_.final_state, result_.summary);
    add_warnings(*s_, result_.summary);
    finished_ = true;
  }
  return result_.summary;
}

RunResult run(const Scenario& s, const StepObserver& observer, int threads) {
  SteppedRun r(s, threads);
  r.advance_to(kInf, observer);
  return r.take();
}

}  // namespace sidestep
