#include "scenario_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>
#include <sstream>

namespace sidestep {

namespace {

// The first aircraft i (by id) whose start is closer than radius to an earlier one,
// and the earliest such j < i. A grid of radius-sized cells keeps it linear in N.
std::optional<std::pair<std::size_t, std::size_t>> first_close_starts(
    const std::vector<AircraftDef>& aircraft, double radius) {
  auto cell = [radius](double v) {  // clamped: far-out coordinates share an edge cell
    return static_cast<long long>(std::clamp(std::floor(v / radius), -1e15, 1e15));
  };
  auto key = [](long long cx, long long cy) {
    return static_cast<std::uint64_t>(cx) * 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(cy);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  cells.reserve(aircraft.size());
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    const Vec2 a = aircraft[i].start;
    const long long cx = cell(a[0]), cy = cell(a[1]);
    std::optional<std::size_t> earliest;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          const Vec2 b = aircraft[j].start;
          if (std::hypot(a[0] - b[0], a[1] - b[1]) < radius && (!earliest || j < *earliest))
            earliest = j;
        }
      }
    if (earliest) return std::make_pair(i, *earliest);
    cells[key(cx, cy)].push_back(i);
  }
  return std::nullopt;
}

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
  void coordinate(const std::string& key, double v) {
    if (!std::isfinite(v)) fail(key, "must be a finite number");
    else if (std::abs(v) > kMaxCoordinate) fail(key, kCoordinateRule);
  }
};

// Finite but absurd values: each rule says why (docs/scenario-format.md, "Limits").
void check_scales(Rules& r, const Scenario& s) {
  const double dt = s.sim.dt, duration = s.sim.duration;
  if (dt < kMinDt)
    r.fail("sim.dt", "must be at least 1e-6 s (a finer step only adds rounding error)");
  else if (dt > duration)
    r.fail("sim.dt", "must be at most sim.duration (a run needs at least one step)");
  else if (duration / dt > kMaxSteps)
    r.fail("sim.duration", "sim.duration / sim.dt must be at most 1e12 steps");
  if (s.model.speed * dt > s.model.radius)
    r.fail("model.speed", "model.speed x sim.dt must be at most model.radius (an aircraft "
                          "that moves farther in one step can pass through another)");
}

void check_aircraft(Rules& r, const Scenario& s) {
  const ModelParams& m = s.model;
  if (s.aircraft.size() < 2)
    r.fail("aircraft", "a scenario needs at least two aircraft (found " +
                           std::to_string(s.aircraft.size()) + ")");
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const AircraftDef& a = s.aircraft[i];
    const std::string key = "aircraft." + std::to_string(i);
    for (double v : {a.start[0], a.start[1]}) r.coordinate(key + ".start", v);
    for (double v : {a.target[0], a.target[1]}) r.coordinate(key + ".target", v);
    r.finite(key + ".bias", a.bias);
    if (a.speed) {
      r.positive(key + ".speed", *a.speed);
      if (*a.speed * s.sim.dt > m.radius)
        r.fail(key + ".speed", "speed x sim.dt must be at most model.radius (an aircraft "
                               "that moves farther in one step can pass through another)");
    }
    if (a.heading) r.finite(key + ".heading", *a.heading);
    const double to_go = std::hypot(a.target[0] - a.start[0], a.target[1] - a.start[1]);
    if (to_go <= m.goal_tolerance)
      r.fail(key + ".target", "must be farther than model.goal_tolerance from start");
  }
  // Two starts closer than r: the CBF would begin outside its safe set.
  if (!r.problem) {
    if (const auto clash = first_close_starts(s.aircraft, m.radius))
      r.fail("aircraft." + std::to_string(clash->first) + ".start",
             "starts closer than model.radius to aircraft " + std::to_string(clash->second));
  }
}

}  // namespace

std::optional<ScenarioProblem> find_parameter_problem(const Scenario& s) {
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
  if (!r.problem) check_scales(r, s);
  return r.problem;
}

std::optional<ScenarioProblem> find_problem(const Scenario& s) {
  if (auto problem = find_parameter_problem(s)) return problem;
  Rules r;
  check_aircraft(r, s);
  return r.problem;
}

}  // namespace sidestep
