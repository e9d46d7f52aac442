#pragma once
// What one aircraft saw and decided in one step, for reading a crowd closely (`sidestep
// inspect`, docs/crowds.md, "Looking at one spell"): its commands, each neighbour's arc
// and line of sight, and the headings its arcs leave free.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics.h"
#include "params.h"
#include "safety_filter.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

struct NeighbourView {
  int id = 0;
  double distance = 0.0;      // m
  double bearing = 0.0;       // rad, from the aircraft to the neighbour
  double half_width = 0.0;    // rad, of the aircraft's unsafe arc against it; 0: out of reach
  bool covers_desired = false;  // the arc contains the aircraft's desired heading
  double bearing_rate = 0.0;  // rad/s, beta_dot of the pair
  bool blocking = false;      // covers the desired heading with |beta_dot| < eps (Def. 1)
  double heading = 0.0;       // rad, the neighbour's heading before the step
  double opinion = 0.0;       // z of the aircraft about this pair after the step (pair coupling)
  double estimate = 0.0;      // zhat, its estimate of the neighbour's opinion after the step
  double attention = 0.0;     // 1/s, E9 of the aircraft's side
};

struct AircraftView {
  double time = 0.0;  // s, of the state the step started from
  int id = 0;
  Mode mode = Mode::cruising;
  double heading = 0.0, desired = 0.0, nominal = 0.0, safe = 0.0;  // rad
  double opinion = 0.0;    // z that steered the nominal heading
  double attention = 0.0;  // 1/s
  bool infeasible = false;
  std::vector<NeighbourView> neighbours;  // every pair the step found, nearest first
  std::vector<HeadingInterval> free;      // free_headings of its arcs
};

// Aircraft a in the step from `before` to `after`, which decided `out` (step() leaves
// after.pairs in the order of out.pair).
AircraftView view_aircraft(const Scenario& s, const State& before, const State& after,
                           const StepOutput& out, int a);

// Which steps to look at: those whose state's time lies in [from, to] (s), every
// `every`-th of them, of aircraft `aircraft`.
struct InspectWindow {
  int aircraft = 0;
  double from = 0.0, to = 0.0;  // s
  long every = 1;
};

// Flies s from its start (one thread, file order: the bits of `run`) to the window's
// end, or until everyone arrives or sim.duration, and views the window's steps.
// counter, if given, is told the steps taken every 100 steps (progress).
std::vector<AircraftView> inspect_window(const Scenario& s, const InspectWindow& w,
                                         const std::function<void(std::int64_t)>& counter = {});

// The window of the aircraft's longest blocking spell in a run's summary, from the step
// before it to the step after it; empty if it never blocked. aircraft < 0: the run's
// longest spell, whoever's it is.
std::optional<InspectWindow> longest_spell_window(const Scenario& s, const Summary& summary,
                                                  int aircraft, long every = 1);

// One view as the JSON row of `sidestep inspect --json` (keys in docs/crowds.md).
nlohmann::json aircraft_view_json(const AircraftView& v);

}  // namespace sidestep
