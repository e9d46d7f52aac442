// Paper Fig. 5: the symmetric crossing over noise seeds.
#include <algorithm>
#include <cmath>

#include "claims.h"
#include "experiments.h"
#include "opinion_transient.h"

namespace sidestep::app::repro {

namespace {

// True when the line from aircraft 0 to aircraft 1 turns anticlockwise over the run:
// the sense of the swap, judged by geometry rather than by the signs of z.
bool swaps_anticlockwise(const Trace& t) {
  double turn = 0.0;  // rad
  for (std::size_t k = 0; k + 1 < t.t.size(); ++k) {
    const double ax = t.x[1][k] - t.x[0][k], ay = t.y[1][k] - t.y[0][k];
    const double bx = t.x[1][k + 1] - t.x[0][k + 1], by = t.y[1][k + 1] - t.y[0][k + 1];
    turn += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return turn >= 0;
}

}  // namespace

SymmetricResult symmetric_experiment(const Inputs& in) {
  SymmetricResult r;
  r.scenario = load_scenario(in, "symmetric.toml");
  r.seeds = in.quick ? 6 : 100;
  r.duration = r.scenario.sim.duration, r.radius = r.scenario.model.radius;
  r.min_separation_filter = r.min_separation_opinion = kInf;
  double saving_sum = 0.0;
  bool have[2] = {false, false};  // a run of each sense kept: [clockwise, anticlockwise]
  for (int seed = 1; seed <= r.seeds; ++seed) {
    Scenario f = with_opinion(r.scenario, false), o = with_opinion(r.scenario, true);
    f.sim.seed = o.sim.seed = static_cast<unsigned long long>(seed);
    Trace b = record_trace(f), t = record_trace(o);
    const bool anticlockwise = swaps_anticlockwise(t);
    r.anticlockwise += anticlockwise;
    r.blocked_filter += counts_as_blocked(longest_blocking(b.summary));
    r.blocked_opinion += counts_as_blocked(longest_blocking(t.summary));
    if (longest_blocking(t.summary) > r.longest_opinion_blocking)
      r.longest_opinion_blocking = longest_blocking(t.summary), r.longest_seed = seed;
    r.flights_lost_separation += (b.summary.safety_violations > 0) + (t.summary.safety_violations > 0);
    r.min_separation_filter = std::min(r.min_separation_filter, b.summary.min_separation);
    r.min_separation_opinion = std::min(r.min_separation_opinion, t.summary.min_separation);
    const double mean = 0.5 * (saving(b.summary, t.summary, 0) + saving(b.summary, t.summary, 1));
    if (std::isfinite(mean)) saving_sum += mean, ++r.saving_runs;
    r.never_arrived_filter += !b.summary.aircraft[0].arrived || !b.summary.aircraft[1].arrived;
    r.unequal_opinion_runs += opinions_unequal(opinion_integral(t, 0), opinion_integral(t, 1));
    if (!have[anticlockwise]) {
      have[anticlockwise] = true;
      SymmetricRun run{seed, anticlockwise, std::move(b), std::move(t), record_trace(o, 1), {}};
      run.transient = opinion_transient(run.with_opinion_every_step);
      r.shown.insert(anticlockwise ? r.shown.begin() : r.shown.end(), std::move(run));
    }
  }
  if (r.saving_runs) r.mean_saving = saving_sum / r.saving_runs;
  return r;
}

}  // namespace sidestep::app::repro
