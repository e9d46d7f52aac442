#pragma once
// Monte Carlo encounters: each run draws its encounter from the spec and flies it
// twice with the same noise seed, the filter only and then with opinions.
// Every run depends only on (sweep seed, run index), so any thread count or shard
// split gives the same records.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "params.h"
#include "sweep_spec.h"

namespace sidestep {

// A run counts as blocked when any aircraft spends at least this long in blocking mode.
inline constexpr double kBlockedAfter = 1.0;  // s (docs/sweep-format.md)

// One aircraft of one run, in both modes. Flight times are NaN for no arrival.
struct AircraftOutcome {
  Vec2 start{}, target{};                                // m, as drawn
  double flight_filter = 0.0, flight_opinion = 0.0;      // s
  double blocking_filter = 0.0, blocking_opinion = 0.0;  // s in blocking mode
};

struct RunRecord {
  std::int64_t run = 0;                 // index within the sweep
  unsigned long long sweep_seed = 0;
  unsigned long long seed = 0;          // the run's noise seed (sim.seed of both flights)
  std::vector<AircraftOutcome> aircraft;
  double min_sep_filter = 0.0, min_sep_opinion = 0.0;    // m
  std::int64_t violations_filter = 0, violations_opinion = 0;  // steps closer than radius
};

// Fraction of flight time the aircraft saves with opinions; NaN if either did not arrive.
double saving(const AircraftOutcome& a);
bool blocked_filter(const RunRecord& r);
bool blocked_opinion(const RunRecord& r);

std::uint64_t run_seed(std::uint64_t sweep_seed, std::int64_t run);

// The scenario run `run` flies (opinion.enabled as in the file; sim.seed = run_seed).
Scenario draw_encounter(const SweepSpec& spec, std::int64_t run);

// Both flights of one drawn scenario.
RunRecord fly_both(const Scenario& drawn, std::int64_t run, unsigned long long sweep_seed);

// Runs [first, last) on `threads` threads, in run order. done (optional) counts
// finished runs for a progress display. Throws std::runtime_error naming the run
// if a draw is not a valid scenario.
std::vector<RunRecord> run_sweep(const SweepSpec& spec, std::int64_t first, std::int64_t last,
                                 int threads, std::atomic<std::int64_t>* done = nullptr);

// The runs of shard k (1-based) of n: a contiguous block [first, last).
struct RunBlock {
  std::int64_t first = 0, last = 0;
};
RunBlock shard_block(std::int64_t runs, int k, int n);

struct SweepSummary {
  std::int64_t runs = 0;
  unsigned long long seed = 0;
  double mean_saving = 0.0, median_saving = 0.0;  // over aircraft of all runs (arrived in both)
  double mean_saving_blocked_runs = 0.0;          // over runs blocked filter-only; NaN if none
  std::int64_t savings_counted = 0;               // aircraft-runs in the mean
  std::int64_t blocked_runs_filter_only = 0, blocked_runs_with_opinion = 0;
  double max_blocking_with_opinion = 0.0;         // s, longest blocking of any aircraft
  std::int64_t safety_violations = 0;             // runs with separation lost, either mode
  std::int64_t safety_violations_filter_only = 0, safety_violations_with_opinion = 0;
  double min_separation = kInf, min_separation_filter_only = kInf,
         min_separation_with_opinion = kInf;      // m
  std::int64_t unarrived_filter_only = 0, unarrived_with_opinion = 0;  // aircraft-runs
};

// records in run order; the result depends on nothing else.
SweepSummary summarise(const std::vector<RunRecord>& records);

}  // namespace sidestep
