#include "metrics.h"

#include <algorithm>
#include <cmath>

namespace sidestep {

Summary start_summary(const Scenario& s) {
  Summary out;
  out.scenario = s.name;
  out.seed = s.sim.seed;
  out.opinion = s.opinion.enabled;
  out.dt = s.sim.dt;
  out.radius = s.model.radius;
  out.separation_tolerance = s.model.separation_tolerance;
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    AircraftSummary a;
    a.id = static_cast<int>(i);
    a.name = s.aircraft[i].name;
    const AircraftDef& d = s.aircraft[i];
    a.straight_distance = std::hypot(d.target[0] - d.start[0], d.target[1] - d.start[1]);
    out.aircraft.push_back(a);
  }
  return out;
}

// Adds the pairs closer than too_close (m) to lost, kept sorted and unique.
static void note_lost_pairs(const PairCommands& pc, double too_close, std::vector<AircraftPair>& lost) {
  for (std::size_t k = 0; k < pc.command.size(); ++k) {
    if (!(pc.command[k].distance < too_close)) continue;
    const AircraftPair p = pc.aircraft[k];
    const auto at = std::lower_bound(lost.begin(), lost.end(), p);
    if (at == lost.end() || *at != p) lost.insert(at, p);
  }
}

void accumulate(const Scenario& s, const StepOutput& step, Summary& out) {
  const double dt = s.sim.dt;
  const Commands& c = step.commands;
  for (std::size_t i = 0; i < out.aircraft.size(); ++i) {
    AircraftSummary& a = out.aircraft[i];
    switch (c.mode[i]) {
      case Mode::arrived: continue;
      case Mode::cruising: a.time_cruising += dt; break;
      case Mode::avoiding: a.time_avoiding += dt; break;
      case Mode::blocking: a.time_blocking += dt; break;
    }
    if (c.mode[i] == Mode::blocking) {
      if (a.blocking_spell == 0.0) a.blocking_spell_start = static_cast<double>(out.steps) * dt;
      a.blocking_spell += dt;
      if (a.blocking_spell > a.longest_blocking)  // the first spell too: longest starts at 0
        a.longest_blocking = a.blocking_spell, a.longest_blocking_start = a.blocking_spell_start;
      out.longest_blocking = std::max(out.longest_blocking, a.longest_blocking);
    } else {
      a.blocking_spell = 0.0;
    }
    a.path_length += aircraft_speed(s, i) * dt;
    a.final_opinion = c.opinion[i];
  }
  out.min_separation = std::min(out.min_separation, step.min_distance);
  const double too_close = s.model.radius - s.model.separation_tolerance;
  if (step.min_distance < too_close) {
    ++out.safety_violations;
    note_lost_pairs(step.pair, too_close, out.lost_pairs);
  }
  out.infeasible_steps += step.infeasible_count;
  ++out.steps;
}

int longest_spell_aircraft(const Summary& s) {
  int best = -1;
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const AircraftSummary& a = s.aircraft[i];
    if (!a.longest_blocking_start) continue;
    if (best >= 0) {
      const AircraftSummary& b = s.aircraft[static_cast<std::size_t>(best)];
      if (a.longest_blocking < b.longest_blocking) continue;
      if (a.longest_blocking == b.longest_blocking &&
          (*a.longest_blocking_start > *b.longest_blocking_start ||
           (*a.longest_blocking_start == *b.longest_blocking_start && a.id > b.id)))
        continue;
    }
    best = static_cast<int>(i);
  }
  return best;
}

double flight_time_saving(double filter_only, double with_opinion) {
  if (std::isnan(filter_only) || std::isnan(with_opinion) || filter_only <= 0.0)
    return std::nan("");
  return (filter_only - with_opinion) / filter_only;
}

void finish_summary(const State& st, Summary& out) {
  out.time = st.time;
  for (std::size_t i = 0; i < out.aircraft.size(); ++i) {
    AircraftSummary& a = out.aircraft[i];
    a.arrived = st.arrived[i] != 0;
    if (a.arrived) a.flight_time = st.arrival_time[i];
  }
}

}  // namespace sidestep
