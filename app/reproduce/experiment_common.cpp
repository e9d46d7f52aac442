#include "experiment_common.h"

#include <algorithm>
#include <cmath>

#include "../options.h"
#include "core/scenario_io.h"

namespace sidestep::app::repro {

Scenario load_scenario(const Inputs& in, const std::string& file, const std::vector<std::string>& overrides) {
  const ScenarioLoad l = load_scenario_file((in.scenarios / file).string(), overrides);
  if (!l.ok()) throw UsageError{l.error};
  return l.scenario;
}

SweepSpec load_spec(const Inputs& in, const std::string& file) {
  const SweepSpecLoad l = load_sweep_spec((in.scenarios / file).string());
  if (!l.ok()) throw UsageError{l.error};
  return l.spec;
}

GridAxis grid_axis(const std::string& text) {
  std::string error;
  GridAxis a = parse_grid_axis(text, error);
  if (!error.empty()) throw UsageError{"map axis " + error};
  return a;
}

Scenario with_opinion(Scenario s, bool on) {
  s.opinion.enabled = on;
  return s;
}

double flight(const Summary& s, std::size_t i) { return s.aircraft[i].flight_time.value_or(NAN); }

double longest_blocking(const Summary& s) {
  double b = 0;
  for (const AircraftSummary& a : s.aircraft) b = std::max(b, a.time_blocking);
  return b;
}

double saving(const Summary& filter_only, const Summary& with_opinions, std::size_t i) {
  AircraftOutcome a;
  a.flight_filter = flight(filter_only, i), a.flight_opinion = flight(with_opinions, i);
  return sidestep::saving(a);
}

double peak(const std::vector<std::vector<double>>& series, std::size_t i) {
  double best = 0.0;
  for (double v : series[i])
    if (std::isfinite(v) && std::abs(v) > std::abs(best)) best = v;
  return best;
}

double opinion_from(const Trace& t, std::size_t i) {
  for (std::size_t k = 0; k < t.t.size(); ++k)
    if (std::isfinite(t.z[i][k]) && t.z[i][k] != 0.0) return t.t[k];
  return NAN;
}

}  // namespace sidestep::app::repro
