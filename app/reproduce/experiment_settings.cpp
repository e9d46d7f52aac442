// The model settings the experiments run with, read from the scenario files.
#include <functional>
#include <utility>

#include "experiments.h"
#include "report_format.h"

namespace sidestep::app::repro {

namespace {

// The model-wide values (not the aircraft, seeds or durations) the report states
// once, by their scenario-file keys.
const std::vector<std::pair<const char*, std::function<double(const Scenario&)>>>& shared_keys() {
  static const std::vector<std::pair<const char*, std::function<double(const Scenario&)>>> keys = {
      {"sim.dt", [](const Scenario& s) { return s.sim.dt; }},
      {"model.speed", [](const Scenario& s) { return s.model.speed; }},
      {"model.radius", [](const Scenario& s) { return s.model.radius; }},
      {"model.cbf_alpha", [](const Scenario& s) { return s.model.cbf_alpha; }},
      {"model.heading_gain", [](const Scenario& s) { return s.model.heading_gain; }},
      {"model.max_turn_rate", [](const Scenario& s) { return s.model.max_turn_rate; }},
      {"model.noise_std", [](const Scenario& s) { return s.model.noise_std; }},
      {"model.noise_per_sqrt_time", [](const Scenario& s) { return double(s.model.noise_per_sqrt_time); }},
      {"model.goal_tolerance", [](const Scenario& s) { return s.model.goal_tolerance; }},
      {"model.blocking_rate_eps", [](const Scenario& s) { return s.model.blocking_rate_eps; }},
      {"model.separation_tolerance", [](const Scenario& s) { return s.model.separation_tolerance; }},
      {"model.sensing_radius", [](const Scenario& s) { return s.model.sensing_radius; }},
      {"opinion.communication", [](const Scenario& s) { return double(s.opinion.communication); }},
      {"opinion.damping", [](const Scenario& s) { return s.opinion.damping; }},
      {"opinion.self_weight", [](const Scenario& s) { return s.opinion.self_weight; }},
      {"opinion.other_weight", [](const Scenario& s) { return s.opinion.other_weight; }},
      {"opinion.k1", [](const Scenario& s) { return s.opinion.k1; }},
      {"opinion.k2", [](const Scenario& s) { return s.opinion.k2; }},
      {"opinion.kz", [](const Scenario& s) { return s.opinion.kz; }},
      {"opinion.estimate_tau", [](const Scenario& s) { return s.opinion.estimate_tau; }},
  };
  return keys;
}

void compare(const std::string& file, const Scenario& s, const Scenario& reference, Settings& out) {
  for (const auto& [key, value] : shared_keys())
    if (value(s) != value(reference))
      out.differences.push_back(file + " sets " + key + " = " + general(value(s)) + " (blocking.toml: " +
                                general(value(reference)) + ")");
}

}  // namespace

Settings settings_experiment(const Inputs& in) {
  const Scenario b = load_scenario(in, "blocking.toml");
  Settings s;
  s.speed = b.model.speed, s.radius = b.model.radius, s.cbf_alpha = b.model.cbf_alpha;
  s.kz = b.opinion.kz, s.dt = b.sim.dt, s.estimate_tau = b.opinion.estimate_tau;
  s.noise_std = b.model.noise_std, s.noise_per_sqrt_time = b.model.noise_per_sqrt_time;
  s.goal_tolerance = b.model.goal_tolerance;
  s.blocking_rate_eps = b.model.blocking_rate_eps, s.separation_tolerance = b.model.separation_tolerance;
  s.damping = b.opinion.damping, s.self_weight = b.opinion.self_weight, s.other_weight = b.opinion.other_weight;
  s.k1 = b.opinion.k1, s.k2 = b.opinion.k2;
  for (const char* file : {"symmetric.toml", "biased.toml", "eight.toml"})
    compare(file, load_scenario(in, file), b, s);
  for (const char* file : {"sweep-paper.toml", "sweep-wide.toml"}) compare(file, load_spec(in, file).base, b, s);
  return s;
}

}  // namespace sidestep::app::repro
