#include "sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "metrics.h"
#include "rng.h"
#include "run.h"
#include "runs_at_once.h"
#include "scenario_io.h"

namespace sidestep {

double saving(const AircraftOutcome& a) {
  return flight_time_saving(a.flight_filter, a.flight_opinion);
}

bool blocked_filter(const RunRecord& r) {
  return std::any_of(r.aircraft.begin(), r.aircraft.end(),
                     [](const AircraftOutcome& a) { return a.blocking_filter >= kBlockedAfter; });
}

bool blocked_opinion(const RunRecord& r) {
  return std::any_of(r.aircraft.begin(), r.aircraft.end(), [](const AircraftOutcome& a) {
    return a.blocking_opinion >= kBlockedAfter;
  });
}

std::uint64_t run_seed(std::uint64_t sweep_seed, std::int64_t run) {
  return splitmix64(splitmix64(sweep_seed) ^ splitmix64(static_cast<std::uint64_t>(run) * 2 + 1));
}

namespace {

// The d-th uniform draw of a run (independent of the noise, which uses seed streams).
double draw_uniform(std::uint64_t seed, std::uint64_t d, const UniformRange& r) {
  const double u = unit_uniform(splitmix64(seed ^ splitmix64(d + 0x5eedULL)));
  return r.low + (r.high - r.low) * (1.0 - u);  // 1 - u in [0, 1)
}

}  // namespace

Scenario draw_encounter(const SweepSpec& spec, std::int64_t run) {
  Scenario s = spec.base;
  const std::uint64_t seed = run_seed(spec.seed, run);
  s.sim.seed = seed;
  for (const AircraftDraw& d : spec.draws) {
    AircraftDef& a = s.aircraft[static_cast<std::size_t>(d.id)];
    const std::uint64_t base = 4 * static_cast<std::uint64_t>(d.id);
    if (d.start_x) a.start[0] = draw_uniform(seed, base + 0, *d.start_x);
    if (d.start_y) a.start[1] = draw_uniform(seed, base + 1, *d.start_y);
    if (d.target_x) a.target[0] = draw_uniform(seed, base + 2, *d.target_x);
    if (d.target_y) a.target[1] = draw_uniform(seed, base + 3, *d.target_y);
  }
  return s;
}

RunRecord fly_both(const Scenario& drawn, std::int64_t run, unsigned long long sweep_seed) {
  Scenario filter = drawn, guided = drawn;
  filter.opinion.enabled = false;
  guided.opinion.enabled = true;
  const Summary a = sidestep::run(filter).summary, b = sidestep::run(guided).summary;
  RunRecord r;
  r.run = run;
  r.sweep_seed = sweep_seed;
  r.seed = drawn.sim.seed;
  const double none = std::nan("");
  for (std::size_t i = 0; i < drawn.aircraft.size(); ++i) {
    AircraftOutcome o;
    o.start = drawn.aircraft[i].start;
    o.target = drawn.aircraft[i].target;
    o.flight_filter = a.aircraft[i].flight_time.value_or(none);
    o.flight_opinion = b.aircraft[i].flight_time.value_or(none);
    o.blocking_filter = a.aircraft[i].time_blocking;
    o.blocking_opinion = b.aircraft[i].time_blocking;
    r.aircraft.push_back(o);
  }
  r.min_sep_filter = a.min_separation;
  r.min_sep_opinion = b.min_separation;
  r.violations_filter = a.safety_violations;
  r.violations_opinion = b.safety_violations;
  return r;
}

std::vector<RunRecord> run_sweep(const SweepSpec& spec, std::int64_t first, std::int64_t last,
                                 int threads, std::atomic<std::int64_t>* done) {
  const std::int64_t n = std::max<std::int64_t>(0, last - first);
  // Every draw is checked before any is flown; each is drawn again to fly (a draw is
  // cheap, and a million kept scenarios are not).
  for (std::int64_t k = first; k < last; ++k)
    if (const std::string problem = validate_scenario(draw_encounter(spec, k)); !problem.empty())
      throw std::runtime_error("run " + std::to_string(k) + " drew an impossible encounter: " +
                               problem + " (check the [sweep] ranges)");
  std::vector<RunRecord> out(static_cast<std::size_t>(n));
  run_at_once(out.size(), threads, [&](std::size_t i) {
    const std::int64_t k = static_cast<std::int64_t>(i);
    out[i] = fly_both(draw_encounter(spec, first + k), first + k, spec.seed);
    if (done) done->fetch_add(1);
  });
  return out;
}

RunBlock shard_block(std::int64_t runs, int k, int n) {
  // runs * k / n without the overflow of runs * k: with runs = q n + r,
  // floor(runs k / n) = q k + floor(r k / n), and r k < n^2 fits.
  const std::int64_t q = runs / n, r = runs % n;
  const auto at = [&](int m) { return q * m + r * m / n; };
  return {at(k - 1), at(k)};
}

SweepSummary summarise(const std::vector<RunRecord>& records) {
  SweepSummary s;
  s.runs = static_cast<std::int64_t>(records.size());
  if (!records.empty()) s.seed = records.front().sweep_seed;
  std::vector<double> savings;
  double blocked_sum = 0.0;
  std::int64_t blocked_count = 0;
  for (const RunRecord& r : records) {
    const bool bf = blocked_filter(r), bo = blocked_opinion(r);
    s.blocked_runs_filter_only += bf;
    s.blocked_runs_with_opinion += bo;
    s.safety_violations_filter_only += r.violations_filter > 0;
    s.safety_violations_with_opinion += r.violations_opinion > 0;
    s.safety_violations += (r.violations_filter > 0 || r.violations_opinion > 0);
    s.min_separation_filter_only = std::min(s.min_separation_filter_only, r.min_sep_filter);
    s.min_separation_with_opinion = std::min(s.min_separation_with_opinion, r.min_sep_opinion);
    for (const AircraftOutcome& a : r.aircraft) {
      s.max_blocking_with_opinion = std::max(s.max_blocking_with_opinion, a.blocking_opinion);
      s.unarrived_filter_only += std::isnan(a.flight_filter);
      s.unarrived_with_opinion += std::isnan(a.flight_opinion);
      const double v = saving(a);
      if (std::isnan(v)) continue;
      savings.push_back(v);
      if (bf) blocked_sum += v, ++blocked_count;
    }
  }
  s.min_separation = std::min(s.min_separation_filter_only, s.min_separation_with_opinion);
  s.savings_counted = static_cast<std::int64_t>(savings.size());
  double sum = 0.0;
  for (double v : savings) sum += v;
  s.mean_saving = savings.empty() ? std::nan("") : sum / static_cast<double>(savings.size());
  s.mean_saving_blocked_runs =
      blocked_count ? blocked_sum / static_cast<double>(blocked_count) : std::nan("");
  if (savings.empty()) {
    s.median_saving = std::nan("");
  } else {
    std::sort(savings.begin(), savings.end());
    const std::size_t m = savings.size() / 2;
    s.median_saving = savings.size() % 2 ? savings[m] : 0.5 * (savings[m - 1] + savings[m]);
  }
  return s;
}

}  // namespace sidestep
