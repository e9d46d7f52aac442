#pragma once
// The scenario description: read-only parameters and aircraft (MuJoCo's mjModel).
// Every parameter is one row of the lists below (in the manner of MuJoCo's
// mjxmacro.h): its type, key, default, unit, rule and meaning. The rows declare the
// fields of the structs here and, through core/param_table.h, drive the file reader,
// the writer, the checks, `--set`, the editor's panels and the key table of
// docs/scenario-format.md. Adding a parameter is one row plus its use. The sources of
// the defaults are in docs/model.md.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "batch_math.h"

namespace sidestep {

using Vec2 = std::array<double, 2>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Limits on finite but absurd values (docs/reliability.md). s, the smallest sim.dt: a
// finer step only adds rounding error; the most steps a run may take.
inline constexpr double kMinDt = 1e-6;
inline constexpr double kMaxSteps = 1e12;
// m, the largest |x| or |y| of a start or target: the broad phase stores floats, whose
// rounding beyond that outgrows the sensing radius (docs/reliability.md).
inline constexpr double kMaxCoordinate = 1e6;

// How an aircraft's opinions couple to its neighbours' (docs/model.md, "Many aircraft").
// pair: one opinion per encounter pair, the paper's two-agent E8 for each pair;
// network: one opinion per aircraft, driven by the mean estimate over its neighbours.
enum class Coupling : unsigned char { pair, network };
inline constexpr std::string_view kCouplingNames[] = {"pair", "network"};

// What E11 reads of the other's opinion (docs/model.md, "The estimate").
// heading: the paper's E11, the other's heading relative to its bearing;
// rotation: the sense in which the line of sight turns, the same for both sides;
// blend: heading for aircraft flying alike, rotation for aircraft meeting head-on.
enum class Estimate : unsigned char { heading, rotation, blend };
inline constexpr std::string_view kEstimateNames[] = {"heading", "rotation", "blend"};

// X(TYPE, KEY, DEFAULT, UNIT, RULE, HELP). UNIT "-" is dimensionless, "" a non-number.
// RULE (core/param_rules.h): finite(), positive(), at_least(0), within(lo, hi), any(); .or_inf(example)
// allows inf (off), .above(key) a relation, .required(), .absent(text[, value]) an
// optional value's meaning when absent, .restarts() a value fixing the run from t = 0,
// .at_most(text, value) a bound that follows other values (the functions below).

// Top level of the file.
#define SIDESTEP_SCENARIO_PARAMS(X) \
  X(std::string, name, "unnamed", "", any(), "shown in titles and summaries")

// [sim]
#define SIDESTEP_SIM_PARAMS(X)                                                              \
  X(double, dt, 0.01, "s", at_least(kMinDt).at_most("sim.duration", longest_dt).restarts(), \
    "integration step (project default)")                                                  \
  X(double, duration, 200.0, "s", positive().at_most("1e12 x sim.dt", longest_duration),   \
    "stop even if not everyone has arrived (project default)")                             \
  X(unsigned long long, seed, 1, "", at_least(0).restarts(), "heading-noise seed")

// [model]
#define SIDESTEP_MODEL_PARAMS(X)                                                            \
  X(double, speed, 1.0, "m/s", positive().at_most("model.radius / sim.dt", fastest_speed), \
    "v, every aircraft's speed unless it gives one (paper)")                               \
  X(double, radius, 1.0, "m", positive(), "r, the safety margin (project default)")        \
  X(double, cbf_alpha, 1.0, "1/s", positive(), "class-K gain alpha of the CBF (project default)") \
  X(double, heading_gain, kInf, "1/s", positive().or_inf(5.0),                             \
    "k of E2; inf: the heading is the safe heading every step (the paper's E3)")           \
  X(double, max_turn_rate, kInf, "rad/s", positive().or_inf(1.0), "heading-rate limit; inf: none") \
  X(double, noise_std, 0.01, "rad per step", at_least(0),                                  \
    "heading noise (paper); rad/sqrt(s) when noise_per_sqrt_time")                         \
  X(bool, noise_per_sqrt_time, false, "", any(),                                           \
    "true: the noise std scales with sqrt(dt) and noise_std is in rad/sqrt(s)")            \
  X(double, goal_tolerance, 0.1, "m", positive(), "arrival distance (project default)")   \
  X(double, blocking_rate_eps, 0.05, "rad/s", positive(),                                  \
    "|beta_dot| below this counts as blocking (Def. 1)")                                   \
  X(double, sensing_radius, kInf, "m", positive().or_inf(20.0).above("model.radius"),      \
    "pairs farther apart do not interact; inf: every pair (a crowd's default: docs/model.md)") \
  X(double, separation_tolerance, 0.01, "m", at_least(0),                                  \
    "a pair closer than radius minus this is a violation (heading noise alone dips ~0.002 m)")

// [opinion]
#define SIDESTEP_OPINION_PARAMS(X)                                                          \
  X(bool, enabled, true, "", any(), "false: the safety filter alone (the blocking baseline)") \
  X(bool, communication, false, "", any(),                                                 \
    "true: each aircraft knows the other's opinion; false: estimates it from its heading (E11)") \
  X(double, damping, 3.0, "1/s", positive(), "d of E8 (paper)")                            \
  X(double, self_weight, 1.0, "-", finite(), "a of E8, the paper's alpha (paper)")         \
  X(double, other_weight, 4.0, "-", finite(), "gamma of E8: weight of the other's opinion (paper)") \
  X(double, k1, 2.0, "rad/s^2", positive(), "attention gain of E9: u = k1 / (|beta_dot| + k2) (paper)") \
  X(double, k2, 0.1, "rad/s", positive(), "attention offset of E9 (paper)")                \
  X(double, kz, 10.0, "-", positive(), "opinion-to-heading gain of E10 (project default)") \
  X(double, estimate_tau, 0.05, "s", at_least(0),                                          \
    "low-pass time constant of the estimate E11; 0: raw (measured, docs/model.md)")         \
  X(Estimate, estimate, Estimate::blend, "", one_of(kEstimateNames),                       \
    "what E11 reads: \"heading\" (the paper's), \"rotation\" (the line of sight's turn) or \"blend\" (weighted by how alike the headings are; docs/model.md)") \
  X(Coupling, coupling, Coupling::pair, "", one_of(kCouplingNames),                        \
    "\"pair\": an opinion per encounter (the paper's); \"network\": one per aircraft over its neighbours") \
  X(double, crowd_detour, 0.9, "rad", within(0.0, 1.5),                                   \
    "keep right in a crowd: while an aircraft has two or more unsafe arcs, E10 steers from its desired heading turned this much clockwise (0: off; docs/model.md)") \
  X(double, crowd_self_weight, 0.0, "-", finite(),                                        \
    "a of E8 for an aircraft with two or more unsafe arcs: 0 lets its opinions follow the estimates instead of holding their first side; self_weight's value gives the paper's E8 in crowds too (docs/model.md)")

// [[aircraft]], one table per aircraft.
#define SIDESTEP_AIRCRAFT_PARAMS(X)                                                         \
  X(std::string, name, "", "", any().absent("\"A1\", \"A2\", ... by position"),            \
    "shown in plots and summaries")                                                         \
  X(Vec2, start, {}, "m", within(-kMaxCoordinate, kMaxCoordinate).required().restarts(),   \
    "[x, y] at t = 0; no two starts closer than model.radius")                             \
  X(Vec2, target, {}, "m", within(-kMaxCoordinate, kMaxCoordinate).required(),             \
    "[x, y]; farther than model.goal_tolerance from the start")                            \
  X(double, bias, 0.0, "-", finite(), "b_i of E8: a preferred side")                       \
  X(std::optional<double>, speed, std::nullopt, "m/s",                                     \
    positive().at_most("model.radius / sim.dt", fastest_speed).absent("model.speed", aircraft_speed), \
    "this aircraft's speed")                                                                \
  X(std::optional<double>, heading, std::nullopt, "rad",                                   \
    finite().restarts().absent("towards the target", initial_heading), "initial heading")  \
  X(bool, opinion, true, "", any(),                                                        \
    "false: flies the filter alone (opinions stay 0, nominal heading = desired heading) "  \
    "while the others keep theirs: a non-cooperative intruder")

#define SIDESTEP_DECLARE_FIELD(TYPE, KEY, DEFAULT, ...) TYPE KEY = DEFAULT;

struct SimParams {
  SIDESTEP_SIM_PARAMS(SIDESTEP_DECLARE_FIELD)
};

struct ModelParams {
  SIDESTEP_MODEL_PARAMS(SIDESTEP_DECLARE_FIELD)
};

struct OpinionParams {
  SIDESTEP_OPINION_PARAMS(SIDESTEP_DECLARE_FIELD)
};

struct AircraftDef {
  SIDESTEP_AIRCRAFT_PARAMS(SIDESTEP_DECLARE_FIELD)
};

struct Scenario {
  SIDESTEP_SCENARIO_PARAMS(SIDESTEP_DECLARE_FIELD)
  SimParams sim;
  ModelParams model;
  OpinionParams opinion;
  std::vector<AircraftDef> aircraft;
};

// Box2D-style creation: take the defaults, then change what you need.
inline Scenario default_scenario() { return Scenario{}; }

// Aircraft i (from 0) of a file before its table is read: named A1, A2, ...
inline AircraftDef default_aircraft(std::size_t i) {
  AircraftDef a;
  a.name = std::string("A").append(std::to_string(i + 1));  // not "A" + ...: GCC 12's false -Wrestrict
  return a;
}

inline double aircraft_speed(const Scenario& s, std::size_t i) {
  return s.aircraft[i].speed.value_or(s.model.speed);
}

// The bounds of .at_most: a run takes at least one step and at most kMaxSteps, and no
// aircraft moves farther than the safety margin in one step (else it could pass
// through another between two steps).
inline double longest_dt(const Scenario& s, std::size_t) { return s.sim.duration; }
inline double longest_duration(const Scenario& s, std::size_t) { return kMaxSteps * s.sim.dt; }
inline double fastest_speed(const Scenario& s, std::size_t) { return s.model.radius / s.sim.dt; }

// rad, the heading at t = 0: the given one, else towards the target.
inline double initial_heading(const Scenario& s, std::size_t i) {
  const AircraftDef& a = s.aircraft[i];
  return a.heading.value_or(batch_atan2_one(a.target[1] - a.start[1], a.target[0] - a.start[0]));
}

}  // namespace sidestep
