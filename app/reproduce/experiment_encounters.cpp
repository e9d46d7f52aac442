// Paper Fig. 3, 6a, 6b and 7: the blocking, biased and eight-aircraft encounters.
#include <algorithm>
#include <cmath>

#include "claims.h"
#include "experiments.h"

namespace sidestep::app::repro {

BlockingResult blocking_experiment(const Inputs& in) {
  BlockingResult r;
  r.scenario = load_scenario(in, "blocking.toml");
  r.seed = r.scenario.sim.seed;
  r.filter_only = record_trace(with_opinion(r.scenario, false));
  r.with_opinion = record_trace(with_opinion(r.scenario, true));
  const Summary &b = r.filter_only.summary, &t = r.with_opinion.summary;
  r.longest_blocking_filter = longest_blocking(b), r.longest_blocking_opinion = longest_blocking(t);
  r.min_separation_filter = b.min_separation, r.min_separation_opinion = t.min_separation;
  for (std::size_t i = 0; i < r.scenario.aircraft.size(); ++i) {
    BlockingAircraft a;
    a.name = r.scenario.aircraft[i].name;
    a.flight_filter = flight(b, i), a.flight_opinion = flight(t, i), a.saving = saving(b, t, i);
    a.path_ratio = t.aircraft[i].path_length / t.aircraft[i].straight_distance;
    a.peak_opinion = peak(r.with_opinion.z, i), a.peak_attention = peak(r.with_opinion.u, i);
    a.seeds_lowest_saving = kInf, a.seeds_highest_saving = -kInf;
    r.aircraft.push_back(a);
  }
  r.noise_seeds = in.quick ? 4 : 10;
  for (int seed = 1; seed <= r.noise_seeds; ++seed) {
    Scenario f = with_opinion(r.scenario, false), o = with_opinion(r.scenario, true);
    f.sim.seed = o.sim.seed = static_cast<unsigned long long>(seed);
    const Summary a = run(f).summary, c = run(o).summary;
    r.blocked_opinion_runs += counts_as_blocked(longest_blocking(c));
    for (std::size_t i = 0; i < r.aircraft.size(); ++i) {
      BlockingAircraft& x = r.aircraft[i];
      const double v = saving(a, c, i);
      x.seeds_lowest_saving = std::min(x.seeds_lowest_saving, v);
      x.seeds_highest_saving = std::max(x.seeds_highest_saving, v);
      x.seeds_mean_saving += v / r.noise_seeds;
    }
  }
  return r;
}

BiasedResult biased_experiment(const Inputs& in) {
  BiasedResult r;
  r.scenario = load_scenario(in, "biased.toml");
  r.bias = r.scenario.aircraft[0].bias;
  r.filter_only = record_trace(with_opinion(r.scenario, false));
  r.with_opinion = record_trace(with_opinion(r.scenario, true));
  const Trace unbiased = record_trace(with_opinion(load_scenario(in, "blocking.toml"), true));
  const Summary &t = r.with_opinion.summary, &u = unbiased.summary;
  for (std::size_t i = 0; i < 2; ++i) {
    r.names[i] = r.scenario.aircraft[i].name;
    r.peak_unbiased[i] = peak(unbiased.z, i), r.peak_biased[i] = peak(r.with_opinion.z, i);
    r.flight_unbiased[i] = flight(u, i), r.flight_biased[i] = flight(t, i);
    r.opinion_from_biased[i] = opinion_from(r.with_opinion, i);
  }
  r.longest_blocking_unbiased = longest_blocking(u), r.longest_blocking_biased = longest_blocking(t);
  r.min_separation_unbiased = u.min_separation, r.min_separation_biased = t.min_separation;
  return r;
}

EightResult eight_experiment(const Inputs& in) {
  EightResult r;
  r.scenario = load_scenario(in, "eight.toml");
  r.aircraft = static_cast<int>(r.scenario.aircraft.size());
  const Summary b = run(with_opinion(r.scenario, false)).summary;
  r.with_opinion = record_trace(with_opinion(r.scenario, true));
  const Summary& t = r.with_opinion.summary;
  for (const AircraftSummary& a : b.aircraft) r.arrived_filter += a.arrived;
  for (const AircraftSummary& a : t.aircraft) r.arrived_opinion += a.arrived;
  r.all_arrived_filter = r.arrived_filter == r.aircraft, r.all_arrived_opinion = r.arrived_opinion == r.aircraft;
  r.longest_blocking_filter = longest_blocking(b), r.longest_blocking_opinion = longest_blocking(t);
  r.min_separation_filter = b.min_separation, r.min_separation_opinion = t.min_separation;
  r.violation_steps_filter = b.safety_violations, r.violation_steps_opinion = t.safety_violations;
  r.end_filter = b.time, r.end_opinion = t.time;
  return r;
}

}  // namespace sidestep::app::repro
