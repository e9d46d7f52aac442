#pragma once
// How much work a command may take on before it starts (docs/reliability.md, "Limits").
// Every estimate is an upper bound computed from the parameters alone; a command
// past its limit exits 2 naming the key, unless --max-work N raises the limit.
#include <cstdint>
#include <string>

#include "params.h"

namespace sidestep {

// aircraft-steps: one aircraft advanced one step. The default admits about ten
// minutes of stepping (crowd-100k.toml's 6e8 fly in about 30 s, docs/scaling.md).
inline constexpr double kDefaultMaxWork = 1e10;
// Runs one sweep process (one shard) flies: each keeps its record in memory.
inline constexpr std::int64_t kMaxShardRuns = 10'000'000;

struct WorkLimits {
  double aircraft_steps = kDefaultMaxWork;  // simulated, over every flight of the command
  double trace_rows = kDefaultMaxWork / 1000;  // --csv trace rows: 1e7 rows, about 1.3 GB
  double pixels = kDefaultMaxWork * 10;        // rendered: frames x pixels (x4 supersampled)
};

// The limits for --max-work N (N aircraft-steps; the others scale with it).
WorkLimits work_limits(double max_work);

// Steps a run of s takes at most (sim.duration / sim.dt rounded up), as a double:
// no overflow whatever the values.
double step_bound(const Scenario& s);

// "" if amount <= limit, else "what: AMOUNT UNIT (detail), more than the limit of
// LIMIT; --max-work NEEDED allows it". needed: the --max-work that admits the amount.
std::string over_limit(const std::string& what, double amount, double limit,
                       const std::string& unit, const std::string& detail, double needed);

// "" or why `flights` flights of s (a sweep: 2 per run) exceed limits.aircraft_steps.
std::string flights_over_limit(const Scenario& s, double flights, const WorkLimits& limits);
// "" or why a sweep block of `runs` runs over base (two flights each, every front end)
// is too much for one process: more than kMaxShardRuns runs, or past the flights limit.
std::string sweep_block_over_limit(const Scenario& base, std::int64_t runs, const WorkLimits& limits);
// "" or why the --csv trace of one flight of s (a row per aircraft per step) is too long.
std::string trace_over_limit(const Scenario& s, const WorkLimits& limits);

}  // namespace sidestep
