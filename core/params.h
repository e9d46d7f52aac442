#pragma once
// The scenario description: read-only parameters and aircraft (MuJoCo's mjModel).
// Every default and its source lives here, in one place (see docs/model.md).
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sidestep {

using Vec2 = std::array<double, 2>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct SimParams {
  double dt = 0.01;         // s, integration step (project default)
  double duration = 200.0;  // s, stop even if not everyone has arrived (project default)
  unsigned long long seed = 1;  // heading-noise seed
};

struct ModelParams {
  double speed = 1.0;          // m/s, v (paper)
  double radius = 1.0;         // m, r, the safety margin (project default)
  double cbf_alpha = 1.0;      // 1/s, CBF class-K gain alpha (project default)
  double heading_gain = kInf;  // 1/s, k of E2; inf: heading = safe heading (paper's E3)
  double max_turn_rate = kInf; // rad/s, heading-rate limit; inf: off
  double noise_std = 0.01;     // rad per step (or rad/sqrt(s), see below), heading noise (paper)
  bool noise_per_sqrt_time = false;  // true: std scales with sqrt(dt), noise_std in rad/sqrt(s)
  double goal_tolerance = 0.1;       // m, arrival distance (project default)
  double blocking_rate_eps = 0.05;   // rad/s, |beta_dot| below this counts as blocking
  double sensing_radius = kInf;      // m, pairs farther apart than this do not interact
  double separation_tolerance = 0.01;  // m, a pair closer than radius - this is a violation (heading noise alone dips ~0.002 m)
};

struct OpinionParams {
  bool enabled = true;         // false: the filter alone (the blocking baseline)
  bool communication = false;  // false: estimate the other's opinion (E11)
  double damping = 3.0;        // 1/s, d (paper)
  double self_weight = 1.0;    // a, the paper's alpha in E8 (paper)
  double other_weight = 4.0;   // gamma (paper)
  double k1 = 2.0;             // rad/s^2, attention gain (paper): u = k1 / (|beta_dot| + k2), 1/s
  double k2 = 0.1;             // rad/s, attention offset k2 (paper)
  double kz = 10.0;            // opinion-to-heading gain kz of E10 (project default)
  double estimate_tau = 0.05;  // s, low-pass time constant of E11; 0: raw (measured, docs/model.md)
};

struct AircraftDef {
  std::string name;
  Vec2 start{0.0, 0.0};   // m
  Vec2 target{0.0, 0.0};  // m
  double bias = 0.0;      // b_i of E8
  std::optional<double> speed;    // m/s; default: model.speed
  std::optional<double> heading;  // rad, initial heading; default: towards the target
};

struct Scenario {
  std::string name = "unnamed";
  SimParams sim;
  ModelParams model;
  OpinionParams opinion;
  std::vector<AircraftDef> aircraft;
};

// Box2D-style creation: take the defaults, then change what you need.
inline Scenario default_scenario() { return Scenario{}; }

inline double aircraft_speed(const Scenario& s, std::size_t i) {
  return s.aircraft[i].speed.value_or(s.model.speed);
}

}  // namespace sidestep
