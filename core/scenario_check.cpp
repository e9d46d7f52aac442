#include "scenario_check.h"

#include <cmath>
#include <sstream>

namespace sidestep {

namespace {
struct Rules {
  std::optional<ScenarioProblem> problem;

  void fail(const std::string& key, const std::string& what) {
    if (!problem) problem = ScenarioProblem{key, what};
  }
  // Finite and > 0 (or >= 0 with allow_zero); `inf` only where allow_inf.
  void positive(const std::string& key, double v, bool allow_zero = false,
                bool allow_inf = false) {
    std::ostringstream got;
    got << " (got " << v << ")";
    if (std::isnan(v) || (std::isinf(v) && !allow_inf))
      fail(key, std::string("must be a finite number") + got.str());
    else if (allow_zero ? v < 0.0 : v <= 0.0)
      fail(key, std::string(allow_zero ? "must be >= 0" : "must be > 0") + got.str());
  }
  void finite(const std::string& key, double v) {
    if (!std::isfinite(v)) fail(key, "must be a finite number");
  }
};
}  // namespace

std::optional<ScenarioProblem> find_problem(const Scenario& s) {
  Rules r;
  r.positive("sim.dt", s.sim.dt);
  r.positive("sim.duration", s.sim.duration);
  const ModelParams& m = s.model;
  r.positive("model.speed", m.speed);
  r.positive("model.radius", m.radius);
  r.positive("model.cbf_alpha", m.cbf_alpha);
  r.positive("model.heading_gain", m.heading_gain, false, true);
  r.positive("model.max_turn_rate", m.max_turn_rate, false, true);
  r.positive("model.noise_std", m.noise_std, true);
  r.positive("model.goal_tolerance", m.goal_tolerance);
  r.positive("model.blocking_rate_eps", m.blocking_rate_eps);
  r.positive("model.sensing_radius", m.sensing_radius, false, true);
  r.positive("model.separation_tolerance", m.separation_tolerance, true);
  if (m.sensing_radius <= m.radius)
    r.fail("model.sensing_radius", "must be larger than model.radius");
  const OpinionParams& o = s.opinion;
  r.positive("opinion.damping", o.damping);
  r.finite("opinion.self_weight", o.self_weight);
  r.finite("opinion.other_weight", o.other_weight);
  r.positive("opinion.k1", o.k1);
  r.positive("opinion.k2", o.k2);
  r.positive("opinion.kz", o.kz);
  r.positive("opinion.estimate_tau", o.estimate_tau, true);
  if (s.aircraft.size() < 2)
    r.fail("aircraft", "a scenario needs at least two aircraft (found " +
                           std::to_string(s.aircraft.size()) + ")");
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const AircraftDef& a = s.aircraft[i];
    const std::string key = "aircraft." + std::to_string(i);
    for (double v : {a.start[0], a.start[1]}) r.finite(key + ".start", v);
    for (double v : {a.target[0], a.target[1]}) r.finite(key + ".target", v);
    r.finite(key + ".bias", a.bias);
    if (a.speed) r.positive(key + ".speed", *a.speed);
    if (a.heading) r.finite(key + ".heading", *a.heading);
    const double to_go = std::hypot(a.target[0] - a.start[0], a.target[1] - a.start[1]);
    if (to_go <= m.goal_tolerance)
      r.fail(key + ".target", "must be farther than model.goal_tolerance from start");
  }
  // Two starts closer than r: the CBF would begin outside its safe set.
  for (std::size_t i = 0; i < s.aircraft.size() && !r.problem; ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Vec2 a = s.aircraft[i].start, b = s.aircraft[j].start;
      if (std::hypot(a[0] - b[0], a[1] - b[1]) < m.radius) {
        r.fail("aircraft." + std::to_string(i) + ".start",
               "starts closer than model.radius to aircraft " + std::to_string(j));
        break;
      }
    }
  return r.problem;
}

}  // namespace sidestep
