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

RunResult run(const Scenario& s, const StepObserver& observer, int threads) {
  RunResult r{start_summary(s), initial_state(s)};
  State& st = r.final_state;
  StepWork work(threads);
  State before;
  const std::int64_t n = max_steps(s);
  for (std::int64_t k = 0; k < n && !all_arrived(st); ++k) {
    if (observer) before = st;
    step(s, st, work);
    accumulate(s, work.output, r.summary);
    if (observer) observer(before, work.output);
  }
  finish_summary(st, r.summary);
  add_warnings(s, r.summary);
  return r;
}

}  // namespace sidestep
