#pragma once
// What one aircraft saw and decided in one step, for reading a crowd closely (`sidestep
// inspect`, docs/crowds.md, "Looking at one spell"): its commands, each neighbour's arc
// and line of sight, and the headings its arcs leave free.
#include <vector>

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

}  // namespace sidestep
