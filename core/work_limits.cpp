#include "work_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sidestep {

WorkLimits work_limits(double max_work) {
  WorkLimits l;
  l.aircraft_steps = max_work;
  l.trace_rows = max_work / 1000;
  l.pixels = max_work * 10;
  return l;
}

double step_bound(const Scenario& s) {
  const double steps = std::ceil(s.sim.duration / s.sim.dt - 1e-9);
  return std::isfinite(steps) ? std::max(steps, 0.0) : HUGE_VAL;
}

std::string over_limit(const std::string& what, double amount, double limit,
                       const std::string& unit, const std::string& detail, double needed) {
  if (amount <= limit) return "";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s: %.3g %s (%s), more than the limit of %.3g; --max-work %.3g allows it "
                "(docs/reliability.md)",
                what.c_str(), amount, unit.c_str(), detail.c_str(), limit, needed);
  return buf;
}

std::string flights_over_limit(const Scenario& s, double flights, const WorkLimits& limits) {
  const double aircraft = static_cast<double>(s.aircraft.size()), steps = step_bound(s);
  const double work = flights * aircraft * steps;
  char detail[160];
  std::snprintf(detail, sizeof detail, "%.0f flights x %.0f aircraft x %.0f steps", flights,
                aircraft, steps);
  return over_limit("sim.duration", work, limits.aircraft_steps, "aircraft-steps", detail, work);
}

std::string sweep_block_over_limit(const Scenario& base, std::int64_t runs, const WorkLimits& limits) {
  if (runs > kMaxShardRuns)
    return "at most " + std::to_string(kMaxShardRuns) +
           " runs per shard (each keeps its record in memory; split the sweep into shards)";
  return flights_over_limit(base, 2.0 * static_cast<double>(runs), limits);
}

std::string trace_over_limit(const Scenario& s, const WorkLimits& limits) {
  const double rows = static_cast<double>(s.aircraft.size()) * step_bound(s);
  char detail[160];
  std::snprintf(detail, sizeof detail, "%zu aircraft x %.0f steps, about %.2g GB", s.aircraft.size(),
                step_bound(s), rows * 130e-9);
  return over_limit("--csv", rows, limits.trace_rows, "trace rows", detail, rows * 1000);
}

}  // namespace sidestep
